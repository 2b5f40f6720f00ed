#pragma once
// Ordered dithering with the 3D blue-noise mask: voxel (x, y, layer) takes
// the material whose cumulative quantity (materials in palette-slot order)
// first exceeds the mask's threshold there. Each voxel is independent of
// every other, so slabs dither in parallel (and would map one-to-one onto a
// GPU thread per voxel); the expected share of each material is exactly its
// quantity, and no state is carried between slabs.
#include "core/dither/blue_noise_mask.h"
#include "core/dither/ditherer.h"

namespace openfab::dither {

class BlueNoiseDitherer final : public Ditherer {
 public:
  // Uses sharedBlueNoiseMask(), fetched at the first slab so that merely
  // naming the method costs nothing.
  BlueNoiseDitherer() = default;
  explicit BlueNoiseDitherer(const BlueNoiseMask& mask) : mask_(&mask) {}

  std::string name() const override { return "blue-noise"; }
  void ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                  std::span<std::uint8_t> slots) override;

 private:
  const BlueNoiseMask* mask_ = nullptr;
};

}  // namespace openfab::dither
