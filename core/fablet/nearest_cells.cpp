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
  const glm::ivec3 middle(1 << (kCellBits - 1));
  tbb::parallel_for(std::size_t(0), rowStarts.size() - 1, [&](std::size_t r) {
    float bound = std::numeric_limits<float>::infinity();
    for (std::size_t i = rowStarts[r]; i < rowStarts[r + 1]; ++i) {
      if (i > rowStarts[r]) bound += cellStep * float(missing[i].x - missing[i - 1].x);
      // The centre of the cell's middle voxels' corner: the cell's centre.
      const glm::vec3 c = centreMm((missing[i] << kCellBits) + middle) - 0.5f * glm::vec3(frame_.voxelSizeMm);
      const float d = surface_.query(c, bound * 1.0001f + 1e-5f).distance;
      bound = d;
      Cell& cell = cells_.at(key(missing[i]));  // no rehash: every key was inserted above
      cell.centre = c;
      // The margin covers float rounding in the distances.
      cell.candidates = surface_.collect(c, (d + 2 * halfDiagonal_) * 1.0001f + 1e-5f);
    }
  });
}

NearestPoint NearestCells::query(const glm::ivec3& v) const {
  const Cell& cell = cells_.at(key({v.x >> kCellBits, v.y >> kCellBits, v.z >> kCellBits}));
  const glm::vec3 p = centreMm(v);
  return surface_.nearestAmong(p, cell.candidates, glm::length(p - cell.centre));
}

std::size_t NearestCells::bytes() const {
  std::size_t total = cells_.size() * (sizeof(Cell) + 16);
  for (const auto& [k, cell] : cells_) total += cell.candidates.capacity() * sizeof(NearestSurface::Candidate);
  return total;
}

}  // namespace openfab::fablet
