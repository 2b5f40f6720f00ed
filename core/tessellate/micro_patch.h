#pragma once
// A patch cut into micropolygons no larger than the voxel (thesis §4.2):
// its micro vertices as surface points named by their owners (so a vertex
// shared with a neighbouring patch is bit-identical there) and its micro
// triangles. Attributes follow from the points: SurfaceFrames interpolates
// positions and normals, the surface phase the mesh attributes.
#include <array>
#include <cstdint>
#include <vector>

#include "core/tessellate/micro_triangulation.h"
#include "core/tessellate/patches.h"

namespace openfab::tessellate {

struct MicroPatch {
  std::vector<SurfacePoint> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // into points
};

// `microEdge`: the longest micro edge wanted (mm). `patterns` keeps the
// triangulations between calls.
void tessellatePatch(const SurfaceFrames& frames, const Patch& patch, double microEdge, MicroPatterns& patterns,
                     MicroPatch& out);

}  // namespace openfab::tessellate
