#pragma once
// Support material (thesis §6.1 "Calculate support", Fig. 6-2). Before
// streaming, an orthographic fixed-point rasterization along the build axis
// records for every voxel column its height: the layers from the plate up
// to the highest that holds material. During output, an empty voxel below
// that layer becomes support material. Heights are 16-bit (26 MB for a
// 12-inch square plate at 300 DPI), as in the support map's PNG.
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
  // The tallest print a map can hold, in layers.
  static constexpr std::int32_t kMaxLayers = 65535;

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
  // Per local column, row by row: its highest populated layer + 1, or 0
  // for none.
  std::span<const std::uint16_t> heights() const { return height_; }
  std::size_t bytes() const { return height_.size() * sizeof(std::uint16_t); }

  // Turns the empty voxels of one layer that lie below their column's top
  // into `supportSlot`; returns how many it filled.
  std::int64_t fillLayer(std::int32_t layer, std::span<std::uint8_t> slots, std::uint8_t supportSlot) const;

 private:
  voxel::VoxelFrame frame_;
  ColumnWindow window_;
  std::vector<std::uint16_t> height_;
};

}  // namespace openfab::support
