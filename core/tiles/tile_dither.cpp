#include "core/tiles/tile_dither.h"

#include <stdexcept>

namespace openfab::tiles {

std::vector<std::uint8_t> ditherTiles(const ModulusGrid& g, const std::vector<TilePattern>& lib,
                                      TileDiffusion diffusion, int loadAxis) {
  if (lib.empty()) throw std::invalid_argument("ditherTiles: empty library");
  if (g.target.size() != std::size_t(g.nx) * g.ny * g.nz) throw std::invalid_argument("ditherTiles: grid size");
  const int s = lib.front().side, d = lib.front().depth();
  const int tx = (g.nx + s - 1) / s, ty = (g.ny + s - 1) / s;
  TileChooser chooser(lib, diffusion, loadAxis, tx, ty);
  std::vector<double> sum(std::size_t(tx) * ty), count(sum.size());
  std::vector<std::uint32_t> choice(sum.size());
  std::vector<std::uint8_t> out(g.target.size(), 0);
  auto element = [&](int x, int y, int z) { return (std::size_t(z) * g.ny + y) * g.nx + x; };
  for (int z0 = 0; z0 < g.nz; z0 += d) {
    const int z1 = std::min(z0 + d, g.nz);
    // Each tile's target: the mean modulus of its real elements.
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0.0);
    for (int z = z0; z < z1; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
          if (const double e = g.target[element(x, y, z)]; e > 0) {
            const std::size_t t = std::size_t(y / s) * tx + x / s;
            sum[t] += e, count[t] += 1;
          }
    for (std::size_t t = 0; t < sum.size(); ++t) sum[t] = count[t] > 0 ? sum[t] / count[t] : 0;
    chooser.chooseLayer(sum, choice);
    for (int z = z0; z < z1; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
          if (g.target[element(x, y, z)] > 0)
            out[element(x, y, z)] = 1 + lib[choice[std::size_t(y / s) * tx + x / s]].at(x % s, y % s, z - z0);
  }
  return out;
}

}  // namespace openfab::tiles
