#include "mixture_fixtures.h"

#include <algorithm>

namespace openfab::dither::testing {

engine::MixtureGrid slabGrid(const TestPrint& print, int firstLayer, int layers) {
  engine::MixtureGrid grid(std::size_t(print.nx) * print.ny * layers, print.capacity);
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < print.ny; ++y)
      for (int x = 0; x < print.nx; ++x) {
        const Mixture m = print.mixture(x, y, firstLayer + z);
        grid.set((std::size_t(z) * print.ny + y) * print.nx + x, m.slots, m.quantities);
      }
  return grid;
}

std::vector<std::uint8_t> ditherPrint(Ditherer& ditherer, const TestPrint& print, int slabLayers,
                                      DitherQuality* quality) {
  const std::size_t layer = std::size_t(print.nx) * print.ny;
  std::vector<std::uint8_t> out(layer * print.nz);
  for (int z0 = 0; z0 < print.nz; z0 += slabLayers) {
    const int layers = std::min(slabLayers, print.nz - z0);
    const engine::MixtureGrid grid = slabGrid(print, z0, layers);
    const SlabShape shape{print.nx, print.ny, layers, z0};
    const std::span<std::uint8_t> slots(out.data() + z0 * layer, layers * layer);
    ditherer.ditherSlab(grid, shape, slots);
    if (quality) quality->addSlab(grid, shape, slots);
  }
  if (quality) quality->finish();
  return out;
}

Totals totals(const TestPrint& print, const std::vector<std::uint8_t>& slots) {
  Totals t;
  for (int z = 0; z < print.nz; ++z)
    for (int y = 0; y < print.ny; ++y)
      for (int x = 0; x < print.nx; ++x) {
        const Mixture m = print.mixture(x, y, z);
        double sum = 0;
        for (float q : m.quantities) sum += q;
        for (std::size_t i = 0; i < m.slots.size(); ++i) t.target[m.slots[i]] += m.quantities[i] / sum;
        const auto s = slots[(std::size_t(z) * print.ny + y) * print.nx + x];
        if (s) t.achieved[s] += 1;
      }
  return t;
}

TestPrint gradedBall(int n) {
  TestPrint p{n, n, n, 3, nullptr};
  p.mixture = [n](int x, int y, int z) {
    const double c = (n - 1) / 2.0, r = 0.45 * n;
    const double dx = x - c, dy = y - c, dz = z - c;
    if (dx * dx + dy * dy + dz * dz > r * r) return Mixture{};
    const float up = float(z) / float(n - 1), side = 0.4f * float(x) / float(n - 1);
    return Mixture{{1, 2, 3}, {(1 - up) * (1 - side), up * (1 - side), side}};
  };
  return p;
}

TestPrint partsPlate(int nx, int ny, int nz) {
  TestPrint p{nx, ny, nz, 16, nullptr};
  p.mixture = [nx, ny](int x, int y, int) {
    const int px = x * 3 / nx, py = y * 2 / ny;
    const int x0 = px * nx / 3, x1 = (px + 1) * nx / 3, y0 = py * ny / 2, y1 = (py + 1) * ny / 2;
    if (x < x0 + 2 || x >= x1 - 2 || y < y0 + 2 || y >= y1 - 2) return Mixture{};
    // The last box shares one material with each of the first two.
    static const std::vector<engine::MaterialSlot> kParts[] = {{3, 4}, {5, 6}, {7}, {8, 9}, {10}, {4, 5}};
    const auto& slots = kParts[py * 3 + px];
    if (slots.size() == 1) return Mixture{slots, {1.f}};
    const float t = 0.1f + 0.8f * float(x - x0) / float(x1 - x0);
    return Mixture{slots, {1 - t, t}};
  };
  return p;
}

}  // namespace openfab::dither::testing
