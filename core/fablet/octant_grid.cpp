#include "core/fablet/octant_grid.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

namespace openfab::fablet {

OctantGrid::OctantGrid(const voxel::VoxelFrame& frame) : frame_(frame) {
  const glm::vec3 size = glm::vec3(frame.voxelSizeMm) * float(1 << kCellBits);
  halfDiagonal_ = 0.5f * glm::length(size);
}

std::uint64_t OctantGrid::key(const glm::ivec3& cell) {
  // 21 bits per axis, offset so that negative cells keep distinct keys.
  auto part = [](int v) { return std::uint64_t(std::uint32_t(v + (1 << 20)) & 0x1fffff); };
  return part(cell.x) | part(cell.y) << 21 | part(cell.z) << 42;
}

glm::vec3 OctantGrid::cellCentre(const glm::ivec3& c) const {
  return voxelCentre((c << kCellBits) + glm::ivec3(1 << (kCellBits - 1))) - 0.5f * glm::vec3(frame_.voxelSizeMm);
}

OctantGrid::Admitted OctantGrid::admit(std::span<const glm::ivec3> voxels) {
  Admitted out;
  if (voxels.empty()) return out;
  ++admits_;
  int lowest = voxels.front().z >> kCellBits, highest = lowest;
  const glm::vec3 half = 0.5f * glm::vec3(frame_.voxelSizeMm);
  for (const glm::ivec3& v : voxels) {
    const glm::ivec3 c = v >> kCellBits;
    lowest = std::min(lowest, c.z);
    highest = std::max(highest, c.z);
    const auto [entry, inserted] = cells_.try_emplace(key(c));
    Cell& cell = entry->second;
    if (inserted) {
      for (int o = 0; o < 8; ++o) {
        const glm::ivec3 corner =
            (c << kCellBits) + glm::ivec3(o & 1, (o >> 1) & 1, (o >> 2) & 1) * (1 << (kCellBits - 1));
        cell.octants[o].centre = voxelCentre(corner + glm::ivec3(1 << (kCellBits - 2))) - half;
      }
      out.made.push_back(c);
    }
    if (cell.admittedIn != admits_) {
      cell.admittedIn = admits_;
      out.cells.push_back(&cell);
    }
  }
  // A stream never comes back below its voxels; cells above them exist
  // only when a caller (the slice preview) moves down, and would stay.
  // Every cell listed lies within [lowest, highest], so none is dropped.
  if (heldLo_ < lowest || heldHi_ > highest)
    std::erase_if(cells_, [&](const auto& entry) {
      const int z = int(entry.first >> 42) - (1 << 20);
      return z < lowest || z > highest;
    });
  heldLo_ = lowest, heldHi_ = highest;
  std::sort(out.made.begin(), out.made.end(), [](const glm::ivec3& a, const glm::ivec3& b) {
    return std::tie(a.z, a.y, a.x) < std::tie(b.z, b.y, b.x);
  });
  return out;
}

void OctantGrid::forRows(const std::vector<glm::ivec3>& cells,
                         const std::function<void(std::size_t, float&)>& build) const {
  std::vector<std::size_t> rowStarts;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (i == 0 || cells[i].y != cells[i - 1].y || cells[i].z != cells[i - 1].z) rowStarts.push_back(i);
  rowStarts.push_back(cells.size());
  const float cellStep = float(frame_.voxelSizeMm.x) * float(1 << kCellBits);
  tbb::parallel_for(std::size_t(0), rowStarts.size() - 1, [&](std::size_t r) {
    float bound = std::numeric_limits<float>::infinity();
    for (std::size_t i = rowStarts[r]; i < rowStarts[r + 1]; ++i) {
      if (i > rowStarts[r]) bound += cellStep * float(cells[i].x - cells[i - 1].x);
      build(i, bound);
    }
  });
}

std::size_t OctantGrid::bytes() const {
  std::size_t n = cells_.size() * (sizeof(Cell) + 64);  // 64: the map's node
  for (const auto& [key, cell] : cells_) {
    for (const Octant& o : cell.octants) n += o.candidates.capacity() * sizeof(NearestSurface::Candidate);
    n += cell.reach.capacity() * sizeof(std::uint32_t);
  }
  return n;
}

}  // namespace openfab::fablet
