#pragma once
// Support material (thesis §6.1 "Calculate support", Fig. 6-2). Before
// streaming, an orthographic fixed-point rasterization along the build axis
// records for every voxel column the highest layer that holds material.
// During output, an empty voxel below that layer becomes support material.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/voxel/voxel_frame.h"

namespace openfab::support {

// The x/y window of the slices, in build-volume voxel indices.
struct ColumnWindow {
  std::int32_t colLo = 0, colHi = 0, rowLo = 0, rowHi = 0;
  std::int32_t width() const { return colHi - colLo; }
  std::int32_t height() const { return rowHi - rowLo; }
};

class SupportMap {
 public:
  SupportMap(const voxel::VoxelFrame& frame, const ColumnWindow& window);

  // Rasterizes triangles (printer mm) into the map. Surfaces come in
  // batches: a displaced surface's micro triangles are made, added and
  // dropped a batch at a time, so the map is exact for the geometry that
  // is printed without holding all of it.
  void addTriangles(std::span<const std::array<glm::dvec3, 3>> triangles);

  // Whether geometry inside `lo`..`hi` (printer mm) could raise the top of
  // any column under it: false once every such column already has a top at
  // or above the box.
  bool couldRaise(const glm::dvec3& lo, const glm::dvec3& hi) const;

  const ColumnWindow& window() const { return window_; }
  // Highest populated layer of local column (x, y), or -1 for none.
  std::int32_t top(std::int32_t x, std::int32_t y) const { return top_[std::size_t(y) * window_.width() + x]; }
  std::span<const std::int32_t> tops() const { return top_; }
  std::size_t bytes() const { return top_.size() * sizeof(std::int32_t); }

  // Turns the empty voxels of one layer that lie below their column's top
  // into `supportSlot`; returns how many it filled.
  std::int64_t fillLayer(std::int32_t layer, std::span<std::uint8_t> slots, std::uint8_t supportSlot) const;

 private:
  voxel::VoxelFrame frame_;
  ColumnWindow window_;
  std::vector<std::int32_t> top_;
};

}  // namespace openfab::support
