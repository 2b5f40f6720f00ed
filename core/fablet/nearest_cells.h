#pragma once
// Fast exact nearest-surface queries for whole slabs (thesis §6.1, "Nearest
// query acceleration"). The print is cut into cells of 8 x 8 x 8 voxels;
// each cell keeps the triangles that can be nearest to any point in it:
//
//   with c the cell centre, r its half diagonal and d(c) the distance from
//   c to the surface, every point p of the cell has d(p) <= d(c) + r, so its
//   nearest triangle T satisfies |c - T| <= |c - p| + |p - T| <= d(c) + 2r.
//
// Collecting the triangles within d(c) + 2r of c (one bounded BVH query per
// cell) and sorting them by |c - T| makes a voxel's query a short scan that
// stops once |c - T| - |c - p| exceeds the best distance found: exact, like
// brute force, at any distance from the surface, but a few triangle tests
// per voxel instead of a BVH traversal.
//
// Deep inside a part the shell [d(c), d(c) + 2r] can cut a large patch of
// surface, and the scan grows with it. So each cell's list is refined once
// for its eight octants (4 x 4 x 4 voxels): the same bound with the
// octant's centre and half the radius, filtering the cell's list (which
// holds every octant's candidates). Halving r halves both the shell and the
// scan's slack |c - p|.
//
// A fablet whose result is the same for every distance beyond a band B
// (distance_band.h) needs exact answers only within B of the surface: a
// voxel there has its nearest triangle within B + R of c, so lists stop
// at that radius, and a cell with nothing within it holds no voxel of the
// band and needs no list at all. A step result needs no more than some
// point nearer than its first step: a voxel's scan stops at the first,
// and an octant (or cell) whose centre's nearest point is that near all
// its voxels gives them that point.
//
// The cells themselves, and their lifetime, are octant_grid.h's.
#include <span>

#include <glm/vec3.hpp>

#include "core/fablet/nearest_index.h"
#include "core/fablet/nearest_surface.h"
#include "core/fablet/octant_grid.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::fablet {

class NearestCells final : public NearestIndex {
 public:
  NearestCells(const NearestSurface& surface, const voxel::VoxelFrame& frame, Exactness exactness = {});

  // Makes the cells of every voxel in `voxels` available, in parallel, and
  // drops cells below the lowest of them.
  void prepare(std::span<const glm::ivec3> voxels) override;
  void queryRun(const glm::ivec3& first, std::span<NearestPoint> out) const override;
  std::size_t bytes() const override { return grid_.bytes(); }

  std::size_t cellCount() const { return grid_.cellCount(); }

 private:
  void build(const glm::ivec3& cell, float& bound);

  const NearestSurface& surface_;
  OctantGrid grid_;
  Exactness exactness_;
};

}  // namespace openfab::fablet
