#include "core/fablet/nearest_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace openfab::fablet {

namespace {

// The margins cover float rounding in the distances.
float withSlack(float d) { return d * 1.0001f + 1e-5f; }

}  // namespace

NearestCells::NearestCells(const NearestSurface& surface, const voxel::VoxelFrame& frame, Exactness exactness)
    : surface_(surface), grid_(frame), exactness_(exactness) {}

void NearestCells::prepare(std::span<const glm::ivec3> voxels) {
  const std::vector<glm::ivec3> made = grid_.admit(voxels).made;
  grid_.forRows(made, [&](std::size_t i, float& bound) { build(made[i], bound); });
}

void NearestCells::build(const glm::ivec3& cell, float& bound) {
  const glm::vec3 c = grid_.cellCentre(cell);
  // A voxel within the band has its nearest triangle within band + R of c.
  const float reach = exactness_.band + grid_.cellRadius();
  const NearestPoint d = bound <= reach ? surface_.query(c, withSlack(bound)) : surface_.queryWithin(c, withSlack(reach));
  bound = d.distance;
  if (!std::isfinite(d.distance)) return;  // no voxel of the band: no lists
  // Several rows build at once, but each cell is its own: no two calls
  // write the same entry, and admit() made every entry before.
  OctantGrid::Cell& entry = grid_.cell(cell);
  if (d.distance + grid_.cellRadius() < exactness_.enough) {
    // Within the first step of every voxel of the cell.
    for (OctantGrid::Octant& oct : entry.octants) oct.settled = d.point;
    return;
  }
  const std::vector<NearestSurface::Candidate> all =
      surface_.collect(c, withSlack(std::min(d.distance + 2 * grid_.cellRadius(), reach)));
  for (OctantGrid::Octant& oct : entry.octants) {
    // (Any point nearer than the first step less the radius settles it.)
    const NearestPoint closest = surface_.nearestAmong(oct.centre, all, c, std::numeric_limits<float>::infinity(),
                                                       exactness_.enough - grid_.octantRadius());
    if (closest.distance + grid_.octantRadius() < exactness_.enough) {
      oct.settled = closest.point;
      continue;
    }
    const float dOct = closest.distance;
    const float limit = withSlack(std::min(dOct + 2 * grid_.octantRadius(), exactness_.band + grid_.octantRadius()));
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
  OctantGrid::RowWalk row(grid_, first.y, first.z);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::ivec3 v = first + glm::ivec3(int(i), 0, 0);
    const OctantGrid::Octant& oct = row.at(v.x);
    if (oct.settled) {
      out[i] = oct.settledAt(grid_.voxelCentre(v));
      continue;
    }
    out[i] = surface_.nearestAmong(grid_.voxelCentre(v), oct.candidates, oct.centre, withSlack(exactness_.band),
                                   exactness_.enough);
  }
}

}  // namespace openfab::fablet
