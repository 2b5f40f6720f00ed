#pragma once
// A triangle snapped to the fixed-point voxel lattice and prepared for
// rasterization along x: its projection onto the (y, z) plane is oriented
// counter-clockwise, and it knows the range of layer centres it spans.
// Triangles seen edge-on from x have no projection and are dropped: the
// neighbouring faces decide the voxels around them.
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "core/voxel/voxel_frame.h"

namespace openfab::voxel {

struct FixedTriangle {
  std::int32_t x[3], y[3], z[3];  // fixed-point, in build-volume voxel units
  std::int32_t firstLayer;        // first layer whose centre plane it can cut
  std::int32_t lastLayer;         // last such layer (inclusive)

  // Snaps a triangle given in mm; nullopt when edge-on from x or when it
  // spans no layer centre.
  static std::optional<FixedTriangle> make(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                                           const VoxelFrame& frame);
  // The same for a triangle already snapped (x, y and z set).
  static std::optional<FixedTriangle> fromSnapped(FixedTriangle t);
};

}  // namespace openfab::voxel
