#pragma once
// Turns previewed slices into RGB images for the slice views.
#include <cstdint>
#include <vector>

#include "ui/preview/slice_result.h"

namespace openfab::ui {

// Colours of the image shown where a slice is void.
inline constexpr std::uint8_t kVoidRgb[3] = {24, 24, 28};

// Each voxel in the display colour of its palette material.
std::vector<std::uint8_t> paletteImage(const SliceResult& slice);

// The support map of a layer: model voxels that rest on model below them
// in grey, overhanging voxels (void below: they need support) in red, and
// voxels of the printer's support material in its colour. `below` is the
// layer underneath, or null for layer 0, which rests on the build plate.
std::vector<std::uint8_t> supportImage(const SliceResult& slice, const SliceResult* below);

}  // namespace openfab::ui
