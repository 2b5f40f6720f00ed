#pragma once
// Mask images for mask-projection stereolithography (paper §6): each layer
// needs one binary mask per material, every voxel (cubic element) filled
// as a block of n x n pixels (15 on the paper's MIP-SL machine, its
// smallest safely buildable feature). The union of a layer's masks is the
// cross-section; masks never overlap.
#include <cstdint>
#include <span>
#include <vector>

#include "core/output/png_encode.h"

namespace openfab::tiles {

struct MaskLayer {
  int nx = 0, ny = 0;                   // voxels
  std::span<const std::uint8_t> slots;  // nx*ny palette slots, 0 = void
};

// One-bit PNG of `slot`'s mask (white = expose), blocks of `block` pixels.
// Rows are produced on demand, so a mask of a full build plate never
// exists in memory at once.
std::vector<std::uint8_t> maskPng(const MaskLayer& layer, std::uint8_t slot, int block = 15);

// The slots present in a layer, in increasing order (one mask each).
std::vector<std::uint8_t> layerMaterials(const MaskLayer& layer);

}  // namespace openfab::tiles
