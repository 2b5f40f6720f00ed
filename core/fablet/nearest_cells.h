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
// Cells are made when the volume stage first needs them and dropped once
// the stream has passed their layers (slabs come bottom up), so the cache
// holds about two layers of cells over the object's footprint, whatever
// the print's height.
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/fablet/nearest_surface.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::fablet {

class NearestCells {
 public:
  static constexpr int kCellBits = 3;  // 8 voxels per cell along each axis

  NearestCells(const NearestSurface& surface, const voxel::VoxelFrame& frame);

  // Makes the cells of every voxel in `voxels` (build-volume indices)
  // available, in parallel, and drops cells below the lowest of them.
  // Not thread-safe; query() may run concurrently once it returns.
  void prepare(std::span<const glm::ivec3> voxels);

  // The nearest surface point to the centre of voxel v (prepared before).
  NearestPoint query(const glm::ivec3& v) const;

  std::size_t cellCount() const { return cells_.size(); }

 private:
  struct Octant {
    glm::vec3 centre;
    std::vector<NearestSurface::Candidate> candidates;
  };
  struct Cell {
    Octant octants[8];
  };
  void build(const glm::ivec3& cell, float& bound, Cell& out) const;
  static std::uint64_t key(const glm::ivec3& cell);
  glm::vec3 centreMm(const glm::ivec3& voxel) const;

  const NearestSurface& surface_;
  voxel::VoxelFrame frame_;
  float halfDiagonal_;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

}  // namespace openfab::fablet
