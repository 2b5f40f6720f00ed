#include "core/dither/ditherer.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/common/error.h"
#include "core/dither/blue_noise_ditherer.h"
#include "core/dither/error_diffusion_ditherer.h"
#include "core/dither/tile_ditherer.h"

namespace openfab::dither {

engine::MaterialSlot largestShare(const engine::MixtureGrid& mixtures, std::size_t v) {
  const auto materials = mixtures.materials(v);
  if (materials.size() <= 1) return materials.empty() ? 0 : materials[0];
  // Shares compare in their integer units, which order as the quantities do.
  const engine::Shares shares = mixtures.quantities(v);
  engine::MaterialSlot best = materials[0];
  std::uint32_t bestUnits = shares.units(0);
  for (std::size_t i = 1; i < materials.size(); ++i)
    // Ties go to the lower slot so the answer does not depend on the order
    // in which the volume stage listed the materials.
    if (const std::uint32_t u = shares.units(i); u > bestUnits || (u == bestUnits && materials[i] < best)) {
      best = materials[i];
      bestUnits = u;
    }
  return best;
}

void ThresholdDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                   std::span<std::uint8_t> slots) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots.size(), 1 << 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      // Void comes in long runs (most of a print's box), skipped a
                      // word of counts at a time.
                      for (std::size_t v = r.begin(); v != r.end();) {
                        const std::size_t solid = mixtures.nextSolid(v, r.end());
                        std::fill(slots.begin() + v, slots.begin() + solid, std::uint8_t(0));
                        if (solid == r.end()) break;
                        slots[solid] = largestShare(mixtures, solid);
                        v = solid + 1;
                      }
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
