#pragma once
// One slab of the print: consecutive layers over the print's x/y window.
// Local voxel v = (layer * rows + row) * columns + column; `origin` is the
// build-volume index of local voxel (0, 0, 0).
#include <cstdint>
#include <span>
#include <vector>

#include "core/voxel/voxel_frame.h"

namespace openfab::engine {

struct SlabInfo {
  std::int32_t columns = 0, rows = 0, layers = 0;
  std::int32_t originColumn = 0, originRow = 0, firstLayer = 0;
  voxel::VoxelFrame frame;

  std::size_t voxelCount() const { return std::size_t(columns) * rows * layers; }
  std::size_t index(std::int32_t layer, std::int32_t row, std::int32_t column) const {
    return (std::size_t(layer) * rows + row) * columns + column;
  }
};

// A run of voxels [x0, x1) of one slab row, in local coordinates.
struct VoxelSpan {
  std::int32_t layer, row, x0, x1;
};

}  // namespace openfab::engine
