#pragma once
// The cells nearest-surface structures keep while the stream passes
// (nearest_cells.h for base meshes, displaced_nearest.h for displaced
// surfaces): the print cut into cells of 8 x 8 x 8 voxels, each split into
// eight octants of 4 x 4 x 4 voxels that keep the primitives that can be
// nearest to one of their voxels, nearest first.
//
// Cells are made when the volume stage first needs them and dropped once
// the stream has passed their layers (slabs come bottom up), so the grid
// holds about two layers of cells over the object's footprint, whatever
// the print's height. A caller that moves down (the slice preview) drops
// the cells above too.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/fablet/nearest_surface.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::fablet {

class OctantGrid {
 public:
  static constexpr int kCellBits = 3;  // 8 voxels per cell along each axis

  struct Octant {
    glm::vec3 centre;
    std::vector<NearestSurface::Candidate> candidates;
    // A surface point nearer than Exactness::enough to every voxel of the
    // octant, which is then each one's answer (no candidates needed).
    std::optional<glm::vec3> settled;
    // For displaced_nearest.h's step results, where each voxel's search
    // starts: the micro triangle found nearest the centre (patch, micro),
    // one of the candidates' own; no patch otherwise.
    std::uint32_t seedPatch = ~0u, seedMicro = 0;
    // The answer for voxel centre p when the octant is settled.
    NearestPoint settledAt(const glm::vec3& p) const {
      NearestPoint n;
      n.point = *settled;
      n.distance = glm::length(p - *settled);
      return n;
    }
  };
  struct Cell {
    Octant octants[8];
    // Every primitive some octant lists, for callers that must keep them
    // available (displaced_nearest.h); empty otherwise.
    std::vector<std::uint32_t> reach;
    // The admit() call that last listed the cell (OctantGrid's own count).
    std::uint64_t admittedIn = 0;
  };
  struct Admitted {
    // The new cells in rows along x (sorted by z, y, x), their octant
    // centres set.
    std::vector<glm::ivec3> made;
    // Every cell of the voxels, new or not, once each in the order the
    // voxels first reach them. The entries stay where they are until a
    // later admit() drops them.
    std::vector<Cell*> cells;
  };

  explicit OctantGrid(const voxel::VoxelFrame& frame);

  // Adds the missing cells of `voxels` (build-volume indices) and drops
  // the cells below the lowest of them and above the highest.
  Admitted admit(std::span<const glm::ivec3> voxels);

  // Calls build(i, bound) for every cell cells[i] (as admit() gives
  // them), rows in parallel. Along a row `bound` carries the previous
  // cell's centre distance (which build sets) plus the step between them:
  // distance is 1-Lipschitz, so it bounds the next centre's distance and
  // only a row's first query is unbounded (infinity).
  void forRows(const std::vector<glm::ivec3>& cells,
               const std::function<void(std::size_t, float&)>& build) const;

  Cell& cell(const glm::ivec3& c) { return cells_.at(key(c)); }
  const Cell& cell(const glm::ivec3& c) const { return cells_.at(key(c)); }
  // The octants holding a run of voxels along x, in order: each cell is
  // looked up once, not once per voxel (the lookups were 2.5 % of the
  // 3-inch Spikes' render).
  class RowWalk {
   public:
    RowWalk(const OctantGrid& grid, int y, int z) : grid_(grid), y_(y), z_(z) {}
    const Octant& at(int x) {
      if (!cell_ || (x >> kCellBits) != cellX_) {
        cellX_ = x >> kCellBits;
        cell_ = &grid_.cell(glm::ivec3(x, y_, z_) >> kCellBits);
      }
      return cell_->octants[octantIndex({x, y_, z_})];
    }

   private:
    const OctantGrid& grid_;
    int y_, z_;
    int cellX_ = 0;
    const Cell* cell_ = nullptr;
  };

  // Centres in printer mm: of a voxel (inline: queries ask once per
  // voxel), and of a cell (the corner its middle voxels share).
  glm::vec3 voxelCentre(const glm::ivec3& v) const {
    return glm::vec3(frame_.centreMm(v.x, 0), frame_.centreMm(v.y, 1), frame_.centreMm(v.z, 2));
  }
  glm::vec3 cellCentre(const glm::ivec3& c) const;
  float cellRadius() const { return halfDiagonal_; }         // centre to corner
  float octantRadius() const { return 0.5f * halfDiagonal_; }

  std::size_t cellCount() const { return cells_.size(); }
  std::size_t bytes() const;

 private:
  static std::uint64_t key(const glm::ivec3& cell);
  // Which of its cell's octants holds voxel v.
  static int octantIndex(const glm::ivec3& v) {
    constexpr int b = kCellBits - 1;
    return ((v.x >> b) & 1) | ((v.y >> b) & 1) << 1 | ((v.z >> b) & 1) << 2;
  }

  voxel::VoxelFrame frame_;
  float halfDiagonal_;
  std::unordered_map<std::uint64_t, Cell> cells_;
  // Cell layers that may hold cells: admit() scans the map for cells to
  // drop only when its voxels leave this range, which a stream does once
  // every 8 layers (a scan per call was 2 % of the 3-inch Spikes, on one
  // thread).
  int heldLo_ = std::numeric_limits<int>::max(), heldHi_ = std::numeric_limits<int>::min();
  std::uint64_t admits_ = 0;
};

}  // namespace openfab::fablet
