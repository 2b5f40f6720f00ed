#pragma once
// Nearest-surface queries on a displaced surface (thesis §6.1, "Nearest
// query acceleration", and §4.5): the distance and attributes the volume
// phase reads come from the micro geometry that is voxelized, not from the
// base mesh.
//
// Two levels, as in the thesis:
//
//  1. The base surface cut into patches (the tessellator's units), each a
//     flat triangle. Its displaced micro triangles lie within the
//     displacement bound b of it, so for a point p
//         |p - flat(P)| - b  <=  |p - displaced(P)|  <=  |p - flat(P)| + b.
//     A BVH of the flat patches gives each new cell (octant_grid.h) the
//     patches that can hold the nearest point of one of its voxels. This
//     level needs no displacement.
//  2. The patches a group of voxels can reach are tessellated and
//     displaced on demand (displaced_patches.h, the same code as the
//     voxelizer, so the same bits) into PatchGeometry: micro triangles in a
//     small BVH. They stay in a cache of fixed size, least recently used
//     first out, since neighbouring groups and slabs reach mostly the same
//     patches.
//
// Once a new cell's patches are displaced, its list, then each octant's,
// is narrowed to the patches that can hold the nearest point of one of
// their voxels, judged by their displaced geometry
// (PatchGeometry::lowerBound: the box or the prism a patch's relief lies
// in). Each cell keeps the union of its octants' lists, which is what must
// stay in the cache while it is queried. A voxel's query scans that list
// nearest first and stops when the bound exceeds the best distance found;
// the patch's BVH skips the rest. Along a run of voxels the previous
// voxel's nearest micro triangle starts the search with a tight bound;
// the chain restarts at every cell boundary (x a multiple of 8), so what a
// voxel gets does not depend on where its run began. For a step result
// (below), the micro triangle nearest the octant's centre, found while
// narrowing, is tested next.
//
// With a distance band B (distance_band.h) only voxels within B of the
// surface need answers: their nearest displaced point is within B + R of
// the cell centre and its flat patch within b more, so flat lists stop at
// B + R + b, and a cell with no flat patch that near displaces nothing.
// A voxel farther than B gets no point (distance infinity). For a step
// result, a voxel's search stops at the first point nearer than its first
// step, and an octant (or a whole cell) whose centre's nearest point is
// within that step of all its voxels gives them that point: no lists, no
// searches.
//
// Distances are exact to a quarter of a voxel (kTolerance): never below
// the true distance, at most that much above it. Deep inside a rounded part a
// whole cap of micro geometry lies within a hair of the nearest distance,
// and only a tolerance lets the search skip it. A query is a function of
// its voxel alone (its octant's list, the patches, fixed search orders),
// so neither the thread count, nor the chunking, nor the cache changes a
// bit of the output.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/fablet/nearest_index.h"
#include "core/fablet/nearest_surface.h"
#include "core/fablet/octant_grid.h"
#include "core/fablet/patch_geometry.h"
#include "core/tessellate/displaced_patches.h"
#include "core/tessellate/patches.h"
#include "core/tessellate/surface_phase.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::fablet {

class DisplacedNearest final : public NearestIndex {
 public:
  static constexpr std::size_t kDefaultCacheBytes = std::size_t(256) << 20;

  // `phase` displaces the surface (its bound must be positive); it is
  // called from prepare() only, on the caller's thread.
  DisplacedNearest(tessellate::SurfacePhase& phase, const voxel::VoxelFrame& frame,
                   std::size_t cacheBytes = kDefaultCacheBytes, Exactness exactness = {});

  void prepare(std::span<const glm::ivec3> voxels) override;
  void queryRun(const glm::ivec3& first, std::span<NearestPoint> out) const override;
  std::size_t bytes() const override;
  // By the patches of relief within reach of each layer, at the mean size
  // of those displaced so far (false before any).
  bool layerOutgrowsCache(std::int32_t firstLayer, std::int32_t lastLayer) const override;

  // Patches displaced so far, counting those displaced again after the
  // cache evicted them (for benchmarks and tests of the cache).
  std::uint64_t patchesDisplaced() const { return displaced_; }
  // Patches held, with their flat triangles, for the heights prepared last
  // (all of them without a distance band).
  std::size_t patchesHeld() const { return windowIds_.size(); }

 private:
  // Makes the window of held patches cover the flat patches that reach
  // heights [lo, hi] (mm), with a window as tall again above, since the
  // stream climbs. The first call also numbers the surface's patches
  // (splitTriangle's order over the base triangles).
  void coverHeights(float lo, float hi);
  // A patch of the window, by its number.
  const tessellate::Patch& patch(std::uint32_t id) const;
  void displace(std::span<const std::uint32_t> patches);
  // Keeps of `list` (resident patches) those that can hold the nearest
  // point to a point within `radius` of `centre`, judged by their
  // displaced geometry, sorted by PatchGeometry::lowerBound from the centre.
  // Returns the centre's nearest point found on the way.
  MicroHit narrow(const glm::vec3& centre, float radius, std::vector<NearestSurface::Candidate>& list) const;
  // The nearest micro triangle to p (within the tolerance) among the
  // patches of `list` (sorted by their bound from `centre`), improving
  // `best`; or the first one found nearer than `enough`.
  void search(const glm::vec3& p, const glm::vec3& centre, std::span<const NearestSurface::Candidate> list,
              MicroHit& best, float enough) const;
  void evict();

  tessellate::SurfacePhase& phase_;
  OctantGrid grid_;
  std::size_t cacheBytes_;
  float bound_;
  float tolerance_;  // mm
  Exactness exactness_;
  // Flat lists reach at most this far from a cell centre (mm): infinity
  // without a distance band.
  float reach_;
  // Only the patches whose flat triangle lies within the window of heights
  // are held, with the BVH of their flat triangles: a query reaches no
  // farther than the band, the cell and the bound, and at 12 inches the
  // whole surface's 460,000 patches held 120 MB.
  std::vector<std::uint32_t> firstPatch_;                  // per base triangle, plus the end
  std::vector<std::array<float, 2>> baseHeights_;          // per base triangle: lowest, highest z
  float windowLo_ = 0, windowHi_ = -1;                     // empty
  std::vector<std::uint32_t> windowIds_;                   // ascending
  std::vector<tessellate::Patch> windowPatches_;           // of windowIds_
  std::unique_ptr<NearestSurface> flat_;  // their flat triangles, numbered as in windowIds_
  std::vector<std::unique_ptr<PatchGeometry>> resident_;  // per patch, null when not cached
  std::vector<std::uint64_t> lastUsed_;                   // prepare() generation per patch
  std::uint64_t generation_ = 0;
  std::size_t residentBytes_ = 0;
  std::size_t freedSinceTrim_ = 0;  // by evict since it last gave pages back
  std::uint64_t displaced_ = 0;
  // Patches displaced with relief (a bound above 0), and their bytes.
  std::uint64_t reliefPatches_ = 0, reliefBytes_ = 0;
  tessellate::PatternsPerThread patterns_;
};

}  // namespace openfab::fablet
