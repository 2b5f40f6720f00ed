#pragma once
// Surface extraction of one slab of palette slots with VTK's discrete flying
// edges (a marching-cubes variant for label maps). The surface of each
// material passes through the midpoints of the edges between its voxels and
// the others, so every vertex sits on the half-voxel lattice and can be
// named exactly by integers: that is what lets slabs be stitched without
// tolerance.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace openfab::exporter {

// A vertex in doubled voxel coordinates: voxel (i, j, k) has its centre at
// (2i, 2j, 2k); an edge midpoint has exactly one odd coordinate.
using LatticePoint = std::array<std::int32_t, 3>;

struct MaterialSurfacePiece {
  std::vector<LatticePoint> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into points
};

// Layers of slots for one contour pass: consecutive layers of width x
// height slots (row-major), the first at global layer `firstLayer`. The
// caller includes the last layer of the previous pass (or an all-void layer
// below the print) so the cells between passes are covered exactly once.
struct SlotLayers {
  int width = 0, height = 0;
  int firstLayer = 0;
  std::vector<std::span<const std::uint8_t>> layers;
};

// Contours the cells between consecutive layers of `input` for each slot in
// `materials`; the x/y border is treated as void so every surface closes.
// Triangles are oriented with normals pointing out of the material.
// Result[i] belongs to materials[i].
std::vector<MaterialSurfacePiece> contourSlots(const SlotLayers& input,
                                               std::span<const std::uint8_t> materials);

}  // namespace openfab::exporter
