#include "core/fablet/nearest_cells.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

namespace openfab::fablet {

NearestCells::NearestCells(const NearestSurface& surface, const voxel::VoxelFrame& frame)
    : surface_(surface), frame_(frame) {
  const glm::vec3 size = glm::vec3(frame.voxelSizeMm) * float(1 << kCellBits);
  halfDiagonal_ = 0.5f * glm::length(size);
}

std::uint64_t NearestCells::key(const glm::ivec3& cell) {
  // 21 bits per axis, offset so that negative cells keep distinct keys.
  auto part = [](int v) { return std::uint64_t(std::uint32_t(v + (1 << 20)) & 0x1fffff); };
  return part(cell.x) | part(cell.y) << 21 | part(cell.z) << 42;
}

glm::vec3 NearestCells::centreMm(const glm::ivec3& voxel) const {
  return glm::vec3(frame_.centreMm(voxel.x, 0), frame_.centreMm(voxel.y, 1), frame_.centreMm(voxel.z, 2));
}

void NearestCells::prepare(std::span<const glm::ivec3> voxels) {
  if (voxels.empty()) return;
  int lowest = voxels.front().z >> kCellBits;
  std::vector<glm::ivec3> missing;
  for (const glm::ivec3& v : voxels) {
    const glm::ivec3 cell(v.x >> kCellBits, v.y >> kCellBits, v.z >> kCellBits);
    lowest = std::min(lowest, cell.z);
    if (!cells_.contains(key(cell))) {
      cells_.emplace(key(cell), Cell{});
      missing.push_back(cell);
    }
  }
  std::erase_if(cells_, [&](const auto& entry) { return int(entry.first >> 42) - (1 << 20) < lowest; });

  // Rows of missing cells along x: within a row each cell's distance bounds
  // the next one's (1-Lipschitz), so only a row's first query is unbounded.
  std::sort(missing.begin(), missing.end(), [](const glm::ivec3& a, const glm::ivec3& b) {
    return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
  });
  std::vector<std::size_t> rowStarts;
  for (std::size_t i = 0; i < missing.size(); ++i)
    if (i == 0 || missing[i].y != missing[i - 1].y || missing[i].z != missing[i - 1].z) rowStarts.push_back(i);
  rowStarts.push_back(missing.size());
  const float cellStep = float(frame_.voxelSizeMm.x) * float(1 << kCellBits);
  tbb::parallel_for(std::size_t(0), rowStarts.size() - 1, [&](std::size_t r) {
    float bound = std::numeric_limits<float>::infinity();
    for (std::size_t i = rowStarts[r]; i < rowStarts[r + 1]; ++i) {
      if (i > rowStarts[r]) bound += cellStep * float(missing[i].x - missing[i - 1].x);
      build(missing[i], bound, cells_.at(key(missing[i])));  // no rehash: every key was inserted above
    }
  });
}

void NearestCells::build(const glm::ivec3& cell, float& bound, Cell& out) const {
  const glm::vec3 half = 0.5f * glm::vec3(frame_.voxelSizeMm);
  // A block's centre is the corner shared by its middle voxels.
  const glm::ivec3 first = cell << kCellBits;
  const glm::vec3 c = centreMm(first + glm::ivec3(1 << (kCellBits - 1))) - half;
  const float d = surface_.query(c, bound * 1.0001f + 1e-5f).distance;
  bound = d;
  // The margins cover float rounding in the distances.
  const std::vector<NearestSurface::Candidate> all = surface_.collect(c, (d + 2 * halfDiagonal_) * 1.0001f + 1e-5f);
  const float octantRadius = 0.5f * halfDiagonal_;
  for (int o = 0; o < 8; ++o) {
    const glm::ivec3 corner = first + glm::ivec3(o & 1, (o >> 1) & 1, (o >> 2) & 1) * (1 << (kCellBits - 1));
    Octant& oct = out.octants[o];
    oct.centre = centreMm(corner + glm::ivec3(1 << (kCellBits - 2))) - half;
    const float dOct = surface_.nearestAmong(oct.centre, all, c).distance;
    const float limit = (dOct + 2 * octantRadius) * 1.0001f + 1e-5f;
    const float shift = glm::length(oct.centre - c);
    for (const NearestSurface::Candidate& k : all) {
      if (k.distance - shift > limit) break;  // sorted: no later one is near enough
      const NearestSurface::Candidate near = surface_.candidate(oct.centre, k.triangle);
      if (near.distance <= limit) oct.candidates.push_back(near);
    }
    std::sort(oct.candidates.begin(), oct.candidates.end());
  }
}

NearestPoint NearestCells::query(const glm::ivec3& v) const {
  const Cell& cell = cells_.at(key({v.x >> kCellBits, v.y >> kCellBits, v.z >> kCellBits}));
  constexpr int b = kCellBits - 1;
  const Octant& oct = cell.octants[((v.x >> b) & 1) | ((v.y >> b) & 1) << 1 | ((v.z >> b) & 1) << 2];
  const glm::vec3 p = centreMm(v);
  return surface_.nearestAmong(p, oct.candidates, oct.centre);
}

}  // namespace openfab::fablet
