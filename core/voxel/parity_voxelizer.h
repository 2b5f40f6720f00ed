#pragma once
// Solid voxelization by the odd-even (parity) rule, thesis §6.1 "Voxelize
// shape". For every row of voxel centres (fixed y, z) a ray is cast along x;
// each triangle the ray crosses flips inside/outside. A voxel is inside iff
// an odd number of crossings lie at or before its centre, i.e. a voxel whose
// centre lies exactly on a surface belongs to the solid that starts there.
//
// Everything is exact: vertices are snapped to a fixed-point lattice, the
// ray-triangle coverage test uses integer edge functions with a top-left
// tie rule (so an edge shared by two triangles is crossed exactly once), and
// the crossing position is compared with voxel centres in 128-bit integer
// arithmetic. Two parts that share a face therefore get neither a gap nor an
// overlap, whatever their triangulation.
#include <cstdint>
#include <span>
#include <vector>

#include "core/voxel/fixed_mesh.h"
#include "core/voxel/fixed_triangle.h"

namespace openfab::voxel {

// The part of one layer being voxelized, in build-volume voxel indices.
struct LayerWindow {
  std::int32_t layer = 0;
  std::int32_t rowLo = 0, rowHi = 0;  // y rows [rowLo, rowHi)
  std::int32_t colLo = 0, colHi = 0;  // x columns [colLo, colHi)
};

// A ray crossing: row y, and the first voxel column at or beyond the hit.
struct Crossing {
  std::int32_t row;
  std::int32_t column;
  bool operator<(const Crossing& o) const { return row != o.row ? row < o.row : column < o.column; }
};

// A run of inside voxels [x0, x1) in one row, clipped to the window.
struct Run {
  std::int32_t row;
  std::int32_t x0, x1;
};

// Appends the crossings of the triangles named by `candidates` (indices
// into `triangles`) with the rows of `window`.
void collectCrossings(std::span<const FixedTriangle> triangles, std::span<const std::uint32_t> candidates,
                      const LayerWindow& window, std::vector<Crossing>& out);
// The same for every triangle of a snapped mesh.
void collectCrossings(const FixedMesh& mesh, const LayerWindow& window, std::vector<Crossing>& out);

// Sorts `crossings` and appends the inside runs they define, row by row in
// increasing (row, x). A row with an odd number of crossings can only come
// from an open mesh; it produces no run and is counted in `openRows`.
void crossingsToRuns(std::vector<Crossing>& crossings, const LayerWindow& window, std::vector<Run>& runs,
                     std::int64_t& openRows);

}  // namespace openfab::voxel
