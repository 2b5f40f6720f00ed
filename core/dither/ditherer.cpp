#include "core/dither/ditherer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/common/error.h"
#include "core/dither/blue_noise_ditherer.h"
#include "core/dither/error_diffusion_ditherer.h"
#include "core/dither/tile_ditherer.h"

namespace openfab::dither {

engine::MaterialSlot largestShare(const engine::MixtureGrid& mixtures, std::size_t v) {
  const auto materials = mixtures.materials(v);
  const auto quantities = mixtures.quantities(v);
  engine::MaterialSlot best = 0;
  float bestQ = -1;
  for (std::size_t i = 0; i < materials.size(); ++i)
    // Ties go to the lower slot so the answer does not depend on the order
    // in which the volume stage listed the materials.
    if (quantities[i] > bestQ || (quantities[i] == bestQ && materials[i] < best)) {
      best = materials[i];
      bestQ = quantities[i];
    }
  return best;
}

void ThresholdDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                   std::span<std::uint8_t> slots) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots.size(), 1 << 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t v = r.begin(); v != r.end(); ++v) slots[v] = largestShare(mixtures, v);
                    });
}

const std::vector<std::string>& ditherMethods() {
  static const std::vector<std::string> names = {"threshold", "floyd-steinberg", "error-diffusion-3d", "blue-noise",
                                                 "tiles"};
  return names;
}

std::unique_ptr<Ditherer> makeDitherer(const std::string& name, const world::FabWorld& world) {
  if (name == "threshold") return std::make_unique<ThresholdDitherer>();
  if (name == "floyd-steinberg") return std::make_unique<ErrorDiffusionDitherer>(DiffusionMode::Layer);
  if (name == "error-diffusion-3d") return std::make_unique<ErrorDiffusionDitherer>(DiffusionMode::Volume);
  if (name == "blue-noise") return std::make_unique<BlueNoiseDitherer>();
  if (name == "tiles") return std::make_unique<TileDitherer>(TileDitherSpec::fromWorld(world));
  std::string known;
  for (const std::string& m : ditherMethods()) known += (known.empty() ? "" : ", ") + m;
  throw InputError("dither", "unknown ditherer '" + name + "' (known: " + known + ")");
}

}  // namespace openfab::dither
