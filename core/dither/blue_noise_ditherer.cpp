#include "core/dither/blue_noise_ditherer.h"

#include <array>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace openfab::dither {

void BlueNoiseDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                   std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  if (mixtures.voxelCount() != layer * shape.nz || slots.size() != layer * shape.nz)
    throw std::invalid_argument("ditherSlab: grid, shape and output sizes differ");
  if (!mask_) mask_ = &sharedBlueNoiseMask();
  const BlueNoiseMask& mask = *mask_;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, std::size_t(shape.ny) * shape.nz),
                    [&](const tbb::blocked_range<std::size_t>& rows) {
    std::array<int, engine::kMaxMaterialsPerVoxel> order;
    for (std::size_t row = rows.begin(); row != rows.end(); ++row) {
      const int y = int(row % shape.ny), z = shape.firstLayer + int(row / shape.ny);
      for (int x = 0; x < shape.nx; ++x) {
        const std::size_t v = row * shape.nx + x;
        const auto materials = mixtures.materials(v);
        if (materials.size() <= 1) {
          slots[v] = materials.empty() ? 0 : materials[0];
          continue;
        }
        // Palette order, so the result does not depend on the order in
        // which the volume stage listed the materials.
        const int k = int(materials.size());
        for (int i = 0; i < k; ++i) order[i] = i;
        for (int i = 1; i < k; ++i)
          for (int j = i; j > 0 && materials[order[j]] < materials[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
        const auto quantities = mixtures.quantities(v);
        const float t = mask.threshold(x, y, z);
        float cumulative = 0;
        engine::MaterialSlot chosen = materials[order[k - 1]];  // guards rounding of the sum
        for (int i = 0; i < k - 1; ++i) {
          cumulative += quantities[order[i]];
          if (t < cumulative) {
            chosen = materials[order[i]];
            break;
          }
        }
        slots[v] = chosen;
      }
    }
  });
}

}  // namespace openfab::dither
