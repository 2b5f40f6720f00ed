#include "core/fablet/nearest_cells.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace openfab::fablet {

NearestCells::NearestCells(const NearestSurface& surface, const voxel::VoxelFrame& frame)
    : surface_(surface), grid_(frame) {}

void NearestCells::prepare(std::span<const glm::ivec3> voxels) {
  const std::vector<glm::ivec3> made = grid_.admit(voxels);
  grid_.forRows(made, [&](std::size_t i, float& bound) { build(made[i], bound); });
}

void NearestCells::build(const glm::ivec3& cell, float& bound) {
  const glm::vec3 c = grid_.cellCentre(cell);
  const float d = surface_.query(c, bound * 1.0001f + 1e-5f).distance;
  bound = d;
  // The margins cover float rounding in the distances.
  const std::vector<NearestSurface::Candidate> all =
      surface_.collect(c, (d + 2 * grid_.cellRadius()) * 1.0001f + 1e-5f);
  // Several rows build at once, but each cell is its own: no two calls
  // write the same entry, and admit() made every entry before.
  for (OctantGrid::Octant& oct : grid_.cell(cell).octants) {
    const float dOct = surface_.nearestAmong(oct.centre, all, c).distance;
    const float limit = (dOct + 2 * grid_.octantRadius()) * 1.0001f + 1e-5f;
    const float shift = glm::length(oct.centre - c);
    for (const NearestSurface::Candidate& k : all) {
      if (k.distance - shift > limit) break;  // sorted: no later one is near enough
      const NearestSurface::Candidate near = surface_.candidate(oct.centre, k.triangle);
      if (near.distance <= limit) oct.candidates.push_back(near);
    }
    std::sort(oct.candidates.begin(), oct.candidates.end());
  }
}

void NearestCells::queryRun(const glm::ivec3& first, std::span<NearestPoint> out) const {
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::ivec3 v = first + glm::ivec3(int(i), 0, 0);
    const OctantGrid::Octant& oct = grid_.octant(v);
    out[i] = surface_.nearestAmong(grid_.voxelCentre(v), oct.candidates, oct.centre);
  }
}

}  // namespace openfab::fablet
