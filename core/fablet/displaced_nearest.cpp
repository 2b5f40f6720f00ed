#include "core/fablet/displaced_nearest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/common/memory.h"
#include "core/tessellate/displaced_patches.h"

namespace openfab::fablet {
namespace {

// Patches displaced per call of the surface phase: enough to fill its
// dispatches, few enough that the batch's micro geometry stays small.
constexpr std::size_t kPatchesPerBatch = 256;

// How far (in voxels) a distance may be above the exact one: a quarter of
// a voxel, half of what the volume phase may be off by (a voxel centre
// is within half a voxel of any point of its voxel), prunes the
// near-equidistant caps (displaced_nearest.h).
constexpr float kTolerance = 0.25f;

// Bounds computed in float are compared with slack, so rounding never
// skips a patch that holds the nearest point (or an equally near one).
float withSlack(float d) { return d * (1.0f + 1e-5f) + 1e-5f; }

// A micro vertex's weights in the patch's own base triangle t. Points on
// base edges and vertices are named by their owner triangle (so that they
// displace identically on both sides); t shares that edge or vertex, so
// each weight moves to t's corner at the same point.
glm::vec3 weightsIn(const tessellate::SurfaceFrames& frames, const tessellate::SurfacePoint& p, std::uint32_t t) {
  if (p.triangle == t) return glm::vec3(p.weights);
  glm::dvec3 w(0.0);
  for (int k = 0; k < 3; ++k)
    if (p.weights[k] != 0.0) w[frames.cornerOf(t, frames.point(p.triangle, k))] += p.weights[k];
  return glm::vec3(w);
}

// A patch's flat triangle, as the flat BVH and PatchGeometry hold it.
std::array<glm::vec3, 3> flatOf(const tessellate::SurfaceFrames& frames, const tessellate::Patch& patch) {
  const std::array<glm::dvec3, 3> c = tessellate::patchCorners(frames, patch);
  return {glm::vec3(c[0]), glm::vec3(c[1]), glm::vec3(c[2])};
}

}  // namespace

DisplacedNearest::DisplacedNearest(tessellate::SurfacePhase& phase, const voxel::VoxelFrame& frame,
                                   std::size_t cacheBytes, Exactness exactness)
    : phase_(phase), grid_(frame), cacheBytes_(cacheBytes), bound_(static_cast<float>(phase.bound())),
      tolerance_(kTolerance * static_cast<float>(std::min({frame.voxelSizeMm.x, frame.voxelSizeMm.y, frame.voxelSizeMm.z}))),
      exactness_(exactness), reach_(exactness.band + grid_.cellRadius() + bound_) {}

void DisplacedNearest::coverHeights(float lo, float hi) {
  if (flat_ && lo >= windowLo_ && hi <= windowHi_) return;
  if (std::isfinite(reach_)) {
    hi += hi - lo;
  } else {
    lo = -std::numeric_limits<float>::infinity(), hi = std::numeric_limits<float>::infinity();
  }
  // A patch lies inside its base triangle, so only base triangles that
  // reach the window are cut into patches (they may be huge: a cube's
  // face), and of theirs only those whose flat triangle reaches it are
  // kept. Numbers ascend, so candidates sort as over the whole surface.
  // The first call numbers the patches on the same pass, on the first
  // prepare() rather than with the stage: at 12 inches that takes a third
  // of a second, which the slices below the part need not wait for.
  const tessellate::SurfaceFrames& frames = phase_.frames();
  const auto T = static_cast<std::uint32_t>(frames.triangleCount());
  const bool numbering = firstPatch_.empty();
  if (numbering) {
    firstPatch_.assign(T + 1, 0);
    baseHeights_.resize(T);
    for (std::uint32_t t = 0; t < T; ++t) {
      float zLo = std::numeric_limits<float>::infinity(), zHi = -zLo;
      for (int c = 0; c < 3; ++c) {
        const float z = static_cast<float>(frames.corner(t, c).z);
        zLo = std::min(zLo, z), zHi = std::max(zHi, z);
      }
      baseHeights_[t] = {zLo, zHi};
    }
  }
  windowIds_.clear();
  windowPatches_.clear();
  std::vector<glm::vec3> corners;
  std::vector<std::array<std::uint32_t, 3>> flat;
  std::vector<tessellate::Patch> patches;
  for (std::uint32_t t = 0; t < T; ++t) {
    const bool reaches = baseHeights_[t][1] >= lo && baseHeights_[t][0] <= hi;
    if (!reaches && !numbering) continue;
    patches.clear();
    tessellate::splitTriangle(frames, t, tessellate::patchEdge(phase_), patches);
    if (numbering) firstPatch_[t + 1] = firstPatch_[t] + static_cast<std::uint32_t>(patches.size());
    if (!reaches) continue;
    for (std::uint32_t k = 0; k < patches.size(); ++k) {
      const std::array<glm::vec3, 3> f = flatOf(frames, patches[k]);
      if (std::max({f[0].z, f[1].z, f[2].z}) < lo || std::min({f[0].z, f[1].z, f[2].z}) > hi) continue;
      const auto i = static_cast<std::uint32_t>(corners.size());
      corners.insert(corners.end(), f.begin(), f.end());
      flat.push_back({i, i + 1, i + 2});
      windowIds_.push_back(firstPatch_[t] + k);
      windowPatches_.push_back(patches[k]);
    }
  }
  if (numbering) {
    resident_.resize(firstPatch_.back());
    lastUsed_.assign(firstPatch_.back(), 0);
  }
  windowIds_.shrink_to_fit();
  windowPatches_.shrink_to_fit();
  flat_ = std::make_unique<NearestSurface>(std::move(corners), std::move(flat));
  windowLo_ = lo, windowHi_ = hi;
}

const tessellate::Patch& DisplacedNearest::patch(std::uint32_t id) const {
  const auto at = std::lower_bound(windowIds_.begin(), windowIds_.end(), id);
  if (at == windowIds_.end() || *at != id)
    throw std::logic_error("DisplacedNearest: patch " + std::to_string(id) + " is outside the window of heights");
  return windowPatches_[std::size_t(at - windowIds_.begin())];
}

void DisplacedNearest::prepare(std::span<const glm::ivec3> voxels) {
  ++generation_;
  // Flat queries start at the centres of the voxels' cells and reach at
  // most reach_ (with slack) from them; a cell more of margin covers
  // rounding.
  if (!voxels.empty()) {
    const auto [lowest, highest] = std::minmax_element(
        voxels.begin(), voxels.end(), [](const glm::ivec3& a, const glm::ivec3& b) { return a.z < b.z; });
    const float margin = withSlack(reach_) + 2 * grid_.cellRadius();
    coverHeights(grid_.cellCentre(*lowest >> OctantGrid::kCellBits).z - margin,
                 grid_.cellCentre(*highest >> OctantGrid::kCellBits).z + margin);
  }
  const OctantGrid::Admitted admitted = grid_.admit(voxels);
  const std::vector<glm::ivec3>& made = admitted.made;

  // 1. Each new cell's flat candidates. The nearest displaced point P of a
  //    voxel p within R (the cell radius) of the centre c is within
  //    d(p) + R <= d(c) + 2R of c, and its flat patch within b more; and
  //    d(c) <= d_flat(c) + b. So every flat patch within d_flat(c) + 2R + 2b,
  //    and, for voxels within the band, within B + R + b.
  std::vector<std::vector<NearestSurface::Candidate>> flat(made.size());
  grid_.forRows(made, [&](std::size_t k, float& bound) {
    const glm::vec3 c = grid_.cellCentre(made[k]);
    const float d = bound <= reach_ ? flat_->query(c, withSlack(bound)).distance
                                    : flat_->queryWithin(c, withSlack(reach_)).distance;
    bound = d;
    if (std::isfinite(d)) flat[k] = flat_->collect(c, withSlack(std::min(d + 2 * grid_.cellRadius() + 2 * bound_, reach_)));
    for (NearestSurface::Candidate& candidate : flat[k]) candidate.triangle = windowIds_[candidate.triangle];
  });

  // 2. Displace what the chunk reaches: the new cells' flat lists and
  //    what the cells made before keep.
  std::vector<std::uint32_t> missing;
  auto need = [&](std::uint32_t id) {
    if (lastUsed_[id] == generation_) return;
    lastUsed_[id] = generation_;
    if (!resident_[id]) missing.push_back(id);
  };
  for (const auto& list : flat)
    for (const NearestSurface::Candidate& c : list) need(c.triangle);
  for (const OctantGrid::Cell* cell : admitted.cells)
    for (std::uint32_t id : cell->reach) need(id);
  std::sort(missing.begin(), missing.end());
  // Patches this chunk does not need make room before each batch comes
  // in: evicting only after the whole chunk let a chunk reaching a new
  // part of the surface hold its flat lists' patches on top of a full
  // cache (at 12 inches, the Spikes' heap 130 MB above the cap).
  for (std::size_t i = 0; i < missing.size(); i += kPatchesPerBatch) {
    evict();
    displace(std::span(missing).subspan(i, std::min(kPatchesPerBatch, missing.size() - i)));
  }

  // 3. Narrow each new cell by the displaced geometry, then its octants.
  //    A point within the first step of every voxel settles them all.
  tbb::parallel_for(std::size_t(0), made.size(), [&](std::size_t k) {
    std::vector<NearestSurface::Candidate> list = std::move(flat[k]);
    const MicroHit centre = narrow(grid_.cellCentre(made[k]), grid_.cellRadius(), list);
    OctantGrid::Cell& cell = grid_.cell(made[k]);
    for (OctantGrid::Octant& o : cell.octants) {
      if (centre.patch != ~0u && centre.distance + grid_.cellRadius() < exactness_.enough) {
        o.settled = centre.point;
        continue;
      }
      o.candidates = list;
      const MicroHit near = narrow(o.centre, grid_.octantRadius(), o.candidates);
      if (near.patch != ~0u && near.distance + grid_.octantRadius() < exactness_.enough) {
        o.settled = near.point;
        o.candidates = {};
      } else if (near.patch != ~0u && exactness_.enough > 0) {
        // A seed for a step result only: on exact queries its tighter start
        // let the tolerance settle on another point than the nearest, which
        // moved the MagicPostcard's image under its face in 3 % of its top
        // slices' voxels. Narrowing keeps the patch (its bound is at most
        // the distance found), so the cell's reach holds it while its
        // voxels search.
        o.seedPatch = near.patch;
        o.seedMicro = near.micro;
      }
    }
    cell.reach.clear();
    for (const OctantGrid::Octant& o : cell.octants)
      for (const NearestSurface::Candidate& c : o.candidates) cell.reach.push_back(c.triangle);
    std::sort(cell.reach.begin(), cell.reach.end());
    cell.reach.erase(std::unique(cell.reach.begin(), cell.reach.end()), cell.reach.end());
    cell.reach.shrink_to_fit();
  });

  // 4. From here on the chunk needs only what its narrowed lists keep; the
  //    rest of the flat candidates may go.
  ++generation_;
  for (const OctantGrid::Cell* cell : admitted.cells)
    for (std::uint32_t id : cell->reach) lastUsed_[id] = generation_;
  evict();
}

MicroHit DisplacedNearest::narrow(const glm::vec3& centre, float radius,
                                  std::vector<NearestSurface::Candidate>& list) const {
  // The displaced patches' own bounds from the centre, nearest first. A
  // patch whose box lies beyond the band (and the radius) is dropped
  // below whatever its bound, and is never searched: its box will do.
  const float beyond = withSlack(exactness_.band + radius);
  for (NearestSurface::Candidate& c : list) c = {resident_[c.triangle]->lowerBound(centre, beyond), c.triangle, {}};
  std::sort(list.begin(), list.end());
  // The centre's distance d, then every patch that can be nearest to a
  // point within r of the centre: its bound from the centre is at most
  // d + 2r (and B + r for points within the band B).
  // (A point nearer than the first step less the radius settles every
  // point within the radius: no need to look further.)
  MicroHit best;
  best.distance = withSlack(exactness_.band + radius);
  search(centre, centre, list, best, exactness_.enough - radius);
  const float limit = withSlack(std::min(best.distance + 2.0f * radius, exactness_.band + radius));
  list.erase(std::find_if(list.begin(), list.end(), [&](const auto& c) { return c.distance > limit; }), list.end());
  list.shrink_to_fit();
  return best;
}

void DisplacedNearest::displace(std::span<const std::uint32_t> ids) {
  const tessellate::SurfaceFrames& frames = phase_.frames();
  // A patch of a triangle whose bound is 0 is its flat triangle (its micro
  // triangles tile it), searched as one triangle; the rest are displaced.
  std::vector<std::uint32_t> displacedIds;
  for (std::uint32_t id : ids) {
    const tessellate::Patch& patch = this->patch(id);
    if (phase_.triangleBound(patch.triangle) > 0) {
      displacedIds.push_back(id);
      continue;
    }
    const std::array<glm::vec3, 3> flat = flatOf(frames, patch);
    std::vector<glm::vec3> corners(flat.begin(), flat.end()), weights;
    for (const tessellate::PatchCorner& c : patch.corners) weights.push_back(glm::vec3(c.weights));
    resident_[id] = std::make_unique<PatchGeometry>(patch.triangle, flat, corners, corners, std::move(weights),
                                                    std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}});
  }
  std::vector<tessellate::Patch> batch;
  for (std::uint32_t id : displacedIds) batch.push_back(patch(id));
  tessellate::DisplacedPatches displaced;
  if (!batch.empty()) tessellate::displacePatches(phase_, batch, patterns_, displaced);
  tbb::parallel_for(std::size_t(0), batch.size(), [&](std::size_t k) {
    const tessellate::MicroPatch& micro = displaced.micro[k];
    const tessellate::Patch& patch = batch[k];
    const std::size_t n = micro.points.size();
    std::vector<glm::vec3> base(n), positions(n), weights(n);
    for (std::size_t i = 0; i < n; ++i) {
      base[i] = glm::vec3(frames.position(micro.points[i]));
      positions[i] = glm::vec3(displaced.position(k, static_cast<std::uint32_t>(i)));
      weights[i] = weightsIn(frames, micro.points[i], patch.triangle);
    }
    resident_[displacedIds[k]] = std::make_unique<PatchGeometry>(patch.triangle, flatOf(frames, patch), base,
                                                                 std::move(positions), std::move(weights),
                                                                 micro.triangles);
  });
  for (std::uint32_t id : ids) residentBytes_ += resident_[id]->bytes();
  for (std::uint32_t id : displacedIds) reliefBytes_ += resident_[id]->bytes();
  displaced_ += ids.size();
  reliefPatches_ += displacedIds.size();
}

bool DisplacedNearest::layerOutgrowsCache(std::int32_t firstLayer, std::int32_t lastLayer) const {
  if (reliefPatches_ == 0 || firstPatch_.empty() || !std::isfinite(reach_) || lastLayer < firstLayer) return false;
  // Each base triangle with relief is within reach of the layers whose
  // heights come within reach (and prepare()'s margin) of its own; summed
  // over the layers as a difference array.
  const float margin = withSlack(reach_) + 2 * grid_.cellRadius();
  const float z0 = grid_.voxelCentre({0, 0, firstLayer}).z;
  const float layerMm = grid_.voxelCentre({0, 0, firstLayer + 1}).z - z0;
  const auto layers = static_cast<std::size_t>(lastLayer - firstLayer) + 1;
  std::vector<std::int64_t> patches(layers + 1, 0);
  for (std::uint32_t t = 0; t + 1 < firstPatch_.size(); ++t) {
    if (!(phase_.triangleBound(t) > 0)) continue;
    const double lo = std::ceil((baseHeights_[t][0] - margin - z0) / layerMm);
    const double hi = std::floor((baseHeights_[t][1] + margin - z0) / layerMm);
    if (hi < 0 || lo > double(layers - 1) || lo > hi) continue;
    const std::int64_t n = firstPatch_[t + 1] - firstPatch_[t];
    patches[static_cast<std::size_t>(std::max(lo, 0.0))] += n;
    patches[static_cast<std::size_t>(std::min(hi, double(layers - 1))) + 1] -= n;
  }
  const double perPatch = double(reliefBytes_) / double(reliefPatches_);
  std::int64_t reached = 0;
  for (std::size_t k = 0; k < layers; ++k) {
    reached += patches[k];
    if (double(reached) * perPatch > double(cacheBytes_)) return true;
  }
  return false;
}

void DisplacedNearest::evict() {
  if (residentBytes_ <= cacheBytes_) return;
  // Least recently used first, down to three quarters of the cap, so the
  // scan over the patches does not run for every chunk; what this chunk
  // needs stays even past the cap (its queries read it).
  std::vector<std::uint32_t> idle;
  for (std::uint32_t id = 0; id < resident_.size(); ++id)
    if (resident_[id] && lastUsed_[id] < generation_) idle.push_back(id);
  std::sort(idle.begin(), idle.end(), [&](auto a, auto b) { return std::tie(lastUsed_[a], a) < std::tie(lastUsed_[b], b); });
  const std::size_t before = residentBytes_;
  for (std::uint32_t id : idle) {
    if (residentBytes_ <= cacheBytes_ / 4 * 3) break;
    residentBytes_ -= resident_[id]->bytes();
    resident_[id].reset();
  }
  // The patches that take the evicted ones' place come in other sizes, and
  // what of the freed blocks they do not reuse stays resident: on the
  // 6-inch Spikes, 23 MB of the peak. Pages go back once a cache's worth
  // has been evicted: the refill touches them again, and where the cache
  // churns (the 12-inch Spikes, about once a layer) a trim at every
  // eviction cost 14 % for 16 MB.
  freedSinceTrim_ += before - residentBytes_;
  if (freedSinceTrim_ < cacheBytes_) return;
  freedSinceTrim_ = 0;
  returnFreeMemory();
}

void DisplacedNearest::search(const glm::vec3& p, const glm::vec3& centre,
                              std::span<const NearestSurface::Candidate> list, MicroHit& best, float enough) const {
  const float shift = glm::length(p - centre);
  for (const NearestSurface::Candidate& c : list) {
    // Sorted by their bound from the centre, which is 1-Lipschitz: no
    // later patch can come nearer.
    if (c.distance - shift > withSlack(best.distance) - tolerance_ || best.distance < enough) break;
    resident_[c.triangle]->search(p, c.triangle, tolerance_, best, enough);
  }
}

void DisplacedNearest::queryRun(const glm::ivec3& first, std::span<NearestPoint> out) const {
  constexpr int kChain = 1 << OctantGrid::kCellBits;
  MicroHit previous;
  OctantGrid::RowWalk row(grid_, first.y, first.z);
  // Replays the chain from the cell boundary before the run's start.
  for (int x = first.x - (first.x & (kChain - 1)); x < first.x + int(out.size()); ++x) {
    const glm::vec3 p = grid_.voxelCentre({x, first.y, first.z});
    const OctantGrid::Octant& o = row.at(x);
    const bool chained = (x & (kChain - 1)) != 0 && previous.patch != ~0u;
    // Settled, or beyond the band with nothing to test: an octant without
    // candidates has no patch within the band of its voxels (most of the
    // 3-inch Spikes' 43 M queries lie deeper than its band).
    if (o.settled || (o.candidates.empty() && !chained)) {
      previous = {};
      if (x >= first.x) out[x - first.x] = o.settled ? o.settledAt(p) : NearestPoint{};
      continue;
    }
    MicroHit best;
    // Farther voxels need no point; the tolerance keeps the answers of
    // voxels just inside the band what they would be without it.
    best.distance = withSlack(exactness_.band) + tolerance_;
    if (chained) resident_[previous.patch]->test(p, previous.patch, previous.micro, best);
    // Where the chain gives no point within the step (its first voxel, or
    // one whose neighbour found nothing), the octant's seed often does: on
    // the 3-inch Spikes such voxels took 3,000 cycles each to find one, and
    // the run 7 % less time with the seed.
    if (o.seedPatch != ~0u && !(best.distance < exactness_.enough))
      resident_[o.seedPatch]->test(p, o.seedPatch, o.seedMicro, best);
    search(p, o.centre, o.candidates, best, exactness_.enough);
    previous = best;
    if (x >= first.x) out[x - first.x] = best.patch == ~0u ? NearestPoint{} : resident_[best.patch]->resolve(best);
  }
}

std::size_t DisplacedNearest::bytes() const {
  return residentBytes_ + grid_.bytes() + (flat_ ? flat_->bytes() : 0) + patterns_.bytes() +
         windowPatches_.capacity() * (sizeof(tessellate::Patch) + sizeof(std::uint32_t)) +
         firstPatch_.capacity() * sizeof(std::uint32_t) + baseHeights_.capacity() * sizeof(baseHeights_[0]) +
         resident_.capacity() * sizeof(resident_[0]) + lastUsed_.capacity() * sizeof(lastUsed_[0]);
}

}  // namespace openfab::fablet
