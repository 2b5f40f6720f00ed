#include "core/engine/displaced_surface.h"

#include <algorithm>
#include <numeric>
#include <unordered_set>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/tessellate/displaced_patches.h"

namespace openfab::engine {
namespace {

// Patches displaced per call of the surface phase.
constexpr std::size_t kPatchesPerBatch = 256;

}  // namespace

DisplacedSurface::DisplacedSurface(tessellate::SurfacePhase& phase, const voxel::VoxelFrame& frame,
                                   const CancelToken* cancel)
    : phase_(phase),
      frame_(frame),
      cancel_(cancel),
      patchEdge_(tessellate::patchEdge(phase)),
      patchMaker_(phase.frames(), patchEdge_) {
  const tessellate::SurfaceFrames& frames = phase.frames();
  const std::size_t T = frames.triangleCount();
  firstLayer_.resize(T);
  for (std::uint32_t t = 0; t < T; ++t) {
    geometry::Box3 b;
    for (int c = 0; c < 3; ++c) b.extend(frames.corner(t, c));
    firstLayer_[t] = reachableLayers(t, b).first;
  }
  order_.resize(T);
  std::iota(order_.begin(), order_.end(), 0u);
  std::stable_sort(order_.begin(), order_.end(), [&](auto a, auto b) { return firstLayer_[a] < firstLayer_[b]; });
}

geometry::Box3 DisplacedSurface::reachOf(std::uint32_t t, geometry::Box3 base) const {
  const geometry::Box3 motion = phase_.triangleMotion(t);
  base.lo += motion.lo;
  base.hi += motion.hi;
  return base;
}

std::pair<int, int> DisplacedSurface::reachableLayers(std::uint32_t t, const geometry::Box3& base) const {
  // One fixed-point unit of slack covers the snapping of micro vertices.
  const geometry::Box3 r = reachOf(t, base);
  const std::int64_t zLo = frame_.toFixed(r.lo.z, 2) - 1, zHi = frame_.toFixed(r.hi.z, 2) + 1;
  return {static_cast<int>(voxel::firstCentreAtOrAbove(zLo)), static_cast<int>(voxel::lastCentreAtOrBelow(zHi))};
}

void DisplacedSurface::displacePatches(std::span<const tessellate::Patch> patches,
                                       std::vector<std::vector<std::array<glm::dvec3, 3>>>& out) const {
  // A patch of a triangle whose bound is 0 is its flat triangle: its micro
  // triangles tile it exactly, so their box and what they show from above
  // are its own (the MagicPostcard's front face: millions of micro
  // triangles fewer). The rest are tessellated and displaced.
  const tessellate::SurfaceFrames& frames = phase_.frames();
  out.resize(patches.size());
  std::vector<tessellate::Patch> work;
  std::vector<std::size_t> worked;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    out[k].clear();
    if (phase_.triangleBound(patches[k].triangle) > 0) {
      work.push_back(patches[k]);
      worked.push_back(k);
      continue;
    }
    out[k].push_back(tessellate::patchCorners(frames, patches[k]));
  }
  if (work.empty()) return;
  tessellate::DisplacedPatches displaced;
  tessellate::displacePatches(phase_, work, patterns_, displaced);
  clamped_ += std::accumulate(displaced.clamped.begin(), displaced.clamped.end(), std::int64_t(0));
  tbb::parallel_for(std::size_t(0), work.size(), [&](std::size_t j) {
    std::vector<std::array<glm::dvec3, 3>>& o = out[worked[j]];
    o.reserve(displaced.micro[j].triangles.size());
    for (const auto& tri : displaced.micro[j].triangles)
      o.push_back({displaced.position(j, tri[0]), displaced.position(j, tri[1]), displaced.position(j, tri[2])});
  });
}

void DisplacedSurface::addPending(const tessellate::Patch& patch, const tessellate::PatchPath& path) {
  const auto [lo, hi] = reachableLayers(patch.triangle, tessellate::patchBox(phase_.frames(), patch));
  // Its pieces' corners are on its edges or inside it, so their boxes are
  // inside its box but for rounding, which a layer's margin covers.
  pending_.push({path, lo - 1, hi + 1, false, false, pendingOrder_++});
}

bool DisplacedSurface::takePending(int first, int last, std::size_t most, std::vector<PendingPatch>& reached,
                                   std::vector<tessellate::Patch>& patches) {
  const tessellate::SurfaceFrames& frames = phase_.frames();
  while (next_ < order_.size() && firstLayer_[order_[next_]] <= last) {
    const std::uint32_t t = order_[next_++];
    addPending(tessellate::wholeTriangle(t), tessellate::PatchPath::whole(t));
  }
  tessellate::Pieces pieces;
  reached.clear();
  patches.clear();
  while (reached.size() < most && !pending_.empty() && pending_.top().firstLayer <= last) {
    const PendingPatch p = pending_.top();
    pending_.pop();
    if (p.lastLayer < first) continue;  // the stream is already past it
    const tessellate::Patch& patch = patchMaker_.make(p.path);
    if (p.leaf) {
      reached.push_back(p);
      patches.push_back(patch);
      continue;
    }
    const int count = tessellate::splitOnce(frames, patch, patchEdge_, p.path.depth, pieces);
    if (count == 0) {
      const auto [lo, hi] = reachableLayers(patch.triangle, tessellate::patchBox(frames, patch));
      pending_.push({p.path, lo, hi, true, false, pendingOrder_++});
    }
    for (int i = 0; i < count; ++i) addPending(pieces[i], p.path.child(i));
  }
  return !reached.empty();
}

const std::vector<const voxel::FixedMesh*>& DisplacedSurface::trianglesFor(int first, int last) {
  // The patches the stream reaches are displaced a batch at a time, and
  // only their micro geometry stays. (Patches put back wait for layers
  // above this band, so the queue hands each patch out once per band.)
  std::vector<PendingPatch> reached;
  std::vector<tessellate::Patch> work;
  std::vector<voxel::FixedMesh> meshes;
  tessellate::DisplacedPatches displaced;
  while (takePending(first, last, kPatchesPerBatch, reached, work)) {
    const std::size_t count = reached.size();
    tessellate::displacePatches(phase_, work, patterns_, displaced);
    meshes.assign(count, {});
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t k) {
      meshes[k] = voxel::FixedMesh(displaced.positions, displaced.firstPoint[k],
                                   displaced.firstPoint[k + 1] - displaced.firstPoint[k], displaced.micro[k].triangles,
                                   frame_);
    });
    for (std::size_t k = 0; k < count; ++k) {
      const PendingPatch& p = reached[k];
      voxel::FixedMesh& micro = meshes[k];
      if (micro.size() == 0) {  // cuts no layer centre
        clamped_ += displaced.clamped[k];
        continue;
      }
      // Reached by its bound long before its triangles cut a layer (a
      // flat part waits out the whole bound): kept, it would be held idle
      // for longer than it is used, so it goes back, costing a second
      // displacement (at 12 inches the insect in amber's wings held 9
      // million idle micro triangles).
      const int idle = micro.firstLayer() - last - 1, used = micro.lastLayer() - micro.firstLayer() + 1;
      if (!p.exact && idle >= used) {
        pending_.push({p.path, micro.firstLayer(), micro.lastLayer(), true, true, pendingOrder_++});
        continue;
      }
      clamped_ += displaced.clamped[k];
      cachedBytes_ += micro.bytes();
      active_.push_back({std::move(micro)});
    }
  }

  pieces_.clear();
  for (const ActivePatch& a : active_)
    if (a.micro.firstLayer() <= last && a.micro.lastLayer() >= first) pieces_.push_back(&a.micro);
  return pieces_;
}

std::size_t DisplacedSurface::finishBand(int last) {
  pieces_.clear();
  const std::size_t before = cachedBytes_;
  // A patch the stream has not passed reaches into the next band, which
  // would displace it again at once if it went now: it stays, less the
  // micro triangles below the next band. The patches are trimmed in
  // parallel: on one thread this was 1 % of the 3-inch Spikes, with the
  // other thread idle.
  tbb::parallel_for(std::size_t(0), active_.size(), [&](std::size_t i) {
    voxel::FixedMesh& micro = active_[i].micro;
    if (micro.lastLayer() > last) micro.dropBelow(last + 1);
  });
  std::erase_if(active_, [&](const ActivePatch& a) { return a.micro.lastLayer() <= last; });
  cachedBytes_ = 0;
  for (const ActivePatch& a : active_) cachedBytes_ += a.micro.bytes();
  return before > cachedBytes_ ? before - cachedBytes_ : 0;
}

void DisplacedSurface::displaceInBatches(const std::function<bool(std::vector<tessellate::Patch>&)>& next,
                                         const std::function<void(TriangleBatch)>& visit) const {
  std::vector<tessellate::Patch> patches;
  std::vector<std::vector<std::array<glm::dvec3, 3>>> displaced;
  std::vector<std::array<glm::dvec3, 3>> flat;
  for (;;) {
    if (cancel_) cancel_->throwIfCancelled();
    patches.clear();
    // Batches of patches, not base triangles: a patch holds at most about
    // 2 * 32^2 micro triangles, so a batch's memory is bounded whatever
    // the mesh's triangle sizes.
    while (patches.size() < kPatchesPerBatch && next(patches)) {}
    if (patches.empty()) return;
    displacePatches(patches, displaced);
    flat.clear();
    for (const auto& d : displaced) flat.insert(flat.end(), d.begin(), d.end());
    visit(flat);
  }
}

std::vector<DisplacedSurface::BasePatch> DisplacedSurface::patchesThatMayMatter(
    const std::function<bool(const geometry::Box3&)>& mayMatter) const {
  const tessellate::SurfaceFrames& frames = phase_.frames();
  std::vector<BasePatch> all;
  std::vector<tessellate::Patch> patches;
  for (std::uint32_t t = 0; t < frames.triangleCount(); ++t) {
    geometry::Box3 base;
    for (int c = 0; c < 3; ++c) base.extend(frames.corner(t, c));
    if (!mayMatter(reachOf(t, base))) continue;
    patches.clear();
    tessellate::splitTriangle(frames, t, patchEdge_, patches);
    for (const auto& p : patches) all.push_back({p, tessellate::patchBox(frames, p)});
  }
  return all;
}

void DisplacedSurface::forEachTriangleFromAbove(const std::function<bool(const geometry::Box3&)>& mayMatter,
                                                const std::function<void(TriangleBatch)>& visit) const {
  // What cannot matter now never will (the caller's answer only turns
  // false as it sees more), so whole surfaces and base triangles are
  // asked first: an insect inside its amber is not even cut into patches.
  if (!mayMatter(reach())) return;
  const std::vector<BasePatch> all = patchesThatMayMatter(mayMatter);
  std::vector<std::uint32_t> order(all.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<double> top(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) top[k] = reachOf(all[k].patch.triangle, all[k].base).hi.z;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return top[a] > top[b]; });
  std::size_t i = 0;
  displaceInBatches(
      [&](std::vector<tessellate::Patch>& out) {
        while (i < order.size()) {
          const BasePatch& p = all[order[i++]];
          if (mayMatter(reachOf(p.patch.triangle, p.base))) {
            out.push_back(p.patch);
            return true;
          }
        }
        return false;
      },
      visit);
}

geometry::Box3 DisplacedSurface::reach() const {
  const tessellate::SurfaceFrames& frames = phase_.frames();
  geometry::Box3 box;
  for (std::uint32_t t = 0; t < frames.triangleCount(); ++t) {
    geometry::Box3 base;
    for (int c = 0; c < 3; ++c) base.extend(frames.corner(t, c));
    const geometry::Box3 r = reachOf(t, base);
    box.extend(r.lo);
    box.extend(r.hi);
  }
  return box;
}

geometry::Box3 DisplacedSurface::displacedBox(const geometry::Box3& keepInside) const {
  // Branch and bound per face of the box: a patch can push the box out
  // along a direction only if its base extreme there lies within the bound
  // of what would still matter (see below), so only patches near the six
  // extremes are displaced, not the whole surface. Base triangles are
  // visited from the most extreme inwards and cut into patches only when
  // reached (a patch's extreme is never beyond its triangle's), since
  // cutting a 12-inch surface into its half a million patches costs more
  // than displacing the few that matter.
  const tessellate::SurfaceFrames& frames = phase_.frames();
  const std::uint32_t T = static_cast<std::uint32_t>(frames.triangleCount());
  std::vector<geometry::Box3> base(T);
  for (std::uint32_t t = 0; t < T; ++t)
    for (int c = 0; c < 3; ++c) base[t].extend(frames.corner(t, c));
  // Out of keepInside by no more than the bound's own rounding (an
  // interval kernel's bound carries a relative slack of 1e-6) counts as
  // touching it. Else a part displaced onto the plate by exactly its
  // bound (the MagicPostcard's border) has every patch of its face reach
  // a millionth of the bound below the plate, and all of them are
  // displaced to check: 6.6 M micro vertices before the first slice.
  geometry::Box3 inside = keepInside;
  inside.lo -= glm::dvec3(2e-6 * phase_.bound());
  inside.hi += glm::dvec3(2e-6 * phase_.bound());
  geometry::Box3 box;
  std::unordered_set<std::uint64_t> done;  // (triangle, patch) already displaced
  std::vector<std::uint32_t> order(T);
  std::vector<double> reachExtreme(T);  // of each base triangle, along the current face
  std::vector<tessellate::Patch> patches;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      // Along the face's outward direction, as a value that decreases
      // outwards (lo as is, hi negated).
      auto extreme = [&](const geometry::Box3& b) { return side ? -b.hi[axis] : b.lo[axis]; };
      std::iota(order.begin(), order.end(), 0u);
      for (std::uint32_t t = 0; t < T; ++t) reachExtreme[t] = extreme(reachOf(t, base[t]));
      std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return reachExtreme[a] < reachExtreme[b]; });
      // A patch matters if it can reach beyond this: the next voxel centre
      // outside the face (a centre on the face is inside, so reaching it
      // counts), or the outside of keepInside (less the bound's rounding).
      auto matters = [&] {
        if (box.empty()) return 1e300;
        const double step = frame_.voxelSizeMm[axis];
        const double face = side ? box.hi[axis] : box.lo[axis];
        const std::int64_t fixed = frame_.toFixed(face, axis);
        const double centre = side ? frame_.centreMm(voxel::lastCentreAtOrBelow(fixed) + 1, axis)
                                   : frame_.centreMm(voxel::firstCentreAtOrAbove(fixed) - 1, axis);
        const double slack = 1e-6 * step;  // for rounding between mm and the lattice
        return side ? std::min(-face, std::max(-centre + slack, -inside.hi[axis]))
                    : std::min(face, std::max(centre + slack, inside.lo[axis]));
      };
      std::size_t next = 0, inTriangle = 0;
      patches.clear();
      displaceInBatches(
          [&](std::vector<tessellate::Patch>& out) {
            for (;;) {
              while (inTriangle < patches.size()) {
                const tessellate::Patch& p = patches[inTriangle];
                const std::uint64_t key = std::uint64_t(p.triangle) << 32 | inTriangle++;
                if (extreme(reachOf(p.triangle, tessellate::patchBox(frames, p))) < matters() && done.insert(key).second) {
                  out.push_back(p);
                  return true;
                }
              }
              if (next >= order.size() || reachExtreme[order[next]] >= matters()) return false;
              patches.clear();
              inTriangle = 0;
              tessellate::splitTriangle(frames, order[next++], patchEdge_, patches);
            }
          },
          [&](TriangleBatch batch) {
            for (const auto& tri : batch)
              for (const auto& p : tri) box.extend(p);
          });
    }
  return box;
}

}  // namespace openfab::engine
