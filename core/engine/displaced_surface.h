#pragma once
// An object whose fablet displaces its surface, streamed slab by slab
// (thesis §6.1 "Tessellate shape", "Surface fablet phase"): base triangles
// enter in order of their lowest reachable layer, are cut into patches,
// and each patch is tessellated into micropolygons, displaced by the
// surface phase and snapped for voxelization (voxel::FixedMesh, keeping
// only micro triangles that cut a layer centre) when the stream first
// reaches it. Base triangles are split into patches only as the stream
// reaches each piece. A patch is reached by the band its displacement
// bound reaches, which for a flat part is many layers before its micro
// triangles cut any: such a patch is put back, to be displaced again when
// the stream reaches them. Patches whose triangles straddle the end of a
// band stay for the next band, less the micro triangles it has passed; the
// rest are dropped, so memory follows the print's cross-section, not the
// object's size (docs/tessellation.md, "Streaming"). Dropping patches the
// next band needs, to keep under a cap, only had them displaced again a
// band later.
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <queue>
#include <span>
#include <vector>

#include "core/common/cancel.h"
#include "core/geometry/triangle_mesh.h"
#include "core/tessellate/displaced_patches.h"
#include "core/tessellate/micro_patch.h"
#include "core/tessellate/patch_path.h"
#include "core/tessellate/surface_phase.h"
#include "core/voxel/fixed_mesh.h"

namespace openfab::engine {

class DisplacedSurface {
 public:
  // `cancel`, when set, is polled between batches of the passes over the
  // whole surface (the box here, the support map), which can take seconds.
  DisplacedSurface(tessellate::SurfacePhase& phase, const voxel::VoxelFrame& frame, const CancelToken* cancel = nullptr);

  // Where the displaced surface can be (mm): each base triangle's box
  // moved by its motion box (SurfacePhase::triangleMotion). Costs nothing.
  geometry::Box3 reach() const;
  // The box of the displaced surface itself (mm), so slice counts and
  // build-volume checks match what is printed rather than the conservative
  // bound. Only the patches that can reach the box's faces are displaced
  // to find it. A face is exact where that matters: patches that could push
  // it out only short of the next voxel centre, and not out of
  // `keepInside`, are left alone, so the box has the same voxel centres
  // as the exact one and leaves `keepInside` iff the exact one does, by
  // more than the bound's own rounding (2e-6 of it). (A flat part whose
  // relief touches its bound all over, such as the MagicPostcard's border,
  // would otherwise displace its whole face.)
  geometry::Box3 displacedBox(const geometry::Box3& keepInside) const;

  // The displaced micro triangles that can cut layers [first, last], one
  // piece per patch, read in place from the patches (a band of a flat part
  // can hold millions of them, too many to copy). Calls come in
  // increasing layer order, each after finishBand for the layer before its
  // first: a band may start inside the last one when a slab ended early
  // (its patches that reach on are still held); the pieces stay valid
  // until finishBand.
  const std::vector<const voxel::FixedMesh*>& trianglesFor(int first, int last);
  // Called once layers up to `last` are voxelized: drops the patches the
  // stream has passed. Returns the bytes of micro geometry it freed.
  std::size_t finishBand(int last);

  // The displaced micro triangles in printer mm, a batch at a time,
  // independent of the stream, of every patch whose reach (its base box
  // moved by its triangle's motion box) `mayMatter` accepts. Patches come
  // from the highest down, and `mayMatter` is asked just before each is
  // displaced, so a caller that only needs what is visible from above (the
  // support map) can skip patches already covered by what it has seen. Its answer for
  // a box may only turn from true to false, as it is asked first for the
  // whole surface and for each base triangle.
  using TriangleBatch = std::span<const std::array<glm::dvec3, 3>>;
  void forEachTriangleFromAbove(const std::function<bool(const geometry::Box3&)>& mayMatter,
                                const std::function<void(TriangleBatch)>& visit) const;

  // Points whose displacement was longer than the bound and was clamped.
  std::int64_t clampedPoints() const { return clamped_; }
  // Memory held: the micro geometry of the patches in use, the queue of
  // pieces waiting, and the tessellation patterns kept.
  std::size_t bytes() const { return microBytes() + pending_.size() * sizeof(PendingPatch) + patterns_.bytes(); }
  // The micro geometry alone.
  std::size_t microBytes() const { return cachedBytes_ + pieces_.capacity() * sizeof(pieces_[0]); }

 private:
  // A patch the stream has reached: its displaced micro geometry, kept
  // from the first layer its micro triangles cut to their last.
  struct ActivePatch {
    voxel::FixedMesh micro;
  };
  // A piece of a base triangle that the stream has not reached, kept
  // unsplit until it does: a tall base triangle would otherwise hold all
  // its patches from its lowest layer to its highest (at 12 inches about
  // 70 MB of them through the insect in amber's dome and wings).
  struct PendingPatch {
    // Held as its path (tessellate/patch_path.h): a quarter of a million
    // of them wait through the 12-inch insect in amber's wings.
    tessellate::PatchPath path;
    // Reachable layers: a final patch's own; a larger piece's one layer
    // wider each way, so it is split before any of its patches is needed.
    int firstLayer = 0, lastLayer = 0;
    bool leaf = false;  // a patch, not to be split further
    // Displaced once and found to cut only layers well above the band that
    // reached it, so put back until the stream reaches those: its layers
    // are then its micro triangles' own (see trianglesFor).
    bool exact = false;
    std::uint64_t order = 0;  // ties go first in, first out
  };
  struct LaterPending {
    bool operator()(const PendingPatch& a, const PendingPatch& b) const {
      return a.firstLayer != b.firstLayer ? a.firstLayer > b.firstLayer : a.order > b.order;
    }
  };
  void addPending(const tessellate::Patch& patch, const tessellate::PatchPath& path);
  // Splits the pieces that layers [first, last] reach and appends the
  // patches among them to `reached`, and the patches themselves to
  // `patches`, up to `most` of them (false: none was left).
  bool takePending(int first, int last, std::size_t most, std::vector<PendingPatch>& reached,
                   std::vector<tessellate::Patch>& patches);

  // Tessellates and displaces the patches into micro triangles in mm.
  void displacePatches(std::span<const tessellate::Patch> patches,
                       std::vector<std::vector<std::array<glm::dvec3, 3>>>& out) const;
  // Where what lies in `base` (of base triangle t) can be displaced to:
  // the box moved by t's motion box, and the layers that box can cut.
  geometry::Box3 reachOf(std::uint32_t t, geometry::Box3 base) const;
  std::pair<int, int> reachableLayers(std::uint32_t t, const geometry::Box3& base) const;
  // Displaces the patches `next` appends (false: no more), a bounded batch
  // at a time.
  void displaceInBatches(const std::function<bool(std::vector<tessellate::Patch>&)>& next,
                         const std::function<void(TriangleBatch)>& visit) const;
  // A patch with its base box.
  struct BasePatch {
    tessellate::Patch patch;
    geometry::Box3 base;
  };
  // The patches of the base triangles whose reach `mayMatter` accepts.
  std::vector<BasePatch> patchesThatMayMatter(const std::function<bool(const geometry::Box3&)>& mayMatter) const;

  tessellate::SurfacePhase& phase_;
  voxel::VoxelFrame frame_;
  const CancelToken* cancel_;
  double patchEdge_;
  std::vector<std::uint32_t> order_;  // base triangles by first reachable layer
  std::vector<int> firstLayer_;       // of each base triangle
  std::size_t next_ = 0;
  std::priority_queue<PendingPatch, std::vector<PendingPatch>, LaterPending> pending_;
  tessellate::PatchMaker patchMaker_;  // makes the patches of pending_'s paths
  std::uint64_t pendingOrder_ = 0;
  std::deque<ActivePatch> active_;
  std::size_t cachedBytes_ = 0;
  mutable std::int64_t clamped_ = 0;
  mutable tessellate::PatternsPerThread patterns_;  // the passes over the whole surface use them too
  std::vector<const voxel::FixedMesh*> pieces_;
};

}  // namespace openfab::engine
