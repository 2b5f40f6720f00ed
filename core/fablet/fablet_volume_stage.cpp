#include "core/fablet/fablet_volume_stage.h"

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

#include <tbb/parallel_for.h>

#include "core/fablet/displaced_nearest.h"
#include "core/fablet/nearest_cells.h"
#include "core/openfl/kernel_abi.h"

namespace openfab::fablet {
namespace {

// Displaced patches kept between the voxelizer's band and the nearest
// queries (tessellate/displacement_memo.h): at 6 inches the Spikes' repeats
// came within 64 MB of each other, and 32 MB held only half of them.
constexpr std::size_t kDisplacedPatchBytes = std::size_t(64) << 20;

// Voxels per group of nearest queries (see runChunk).
constexpr std::size_t kNearestGroup = std::size_t(1) << 15;

// The distance a voxel beyond the band reads: farther than the band by a
// margin no float rounding of the fablet's thresholds comes near.
float beyondBand(float band) { return 2 * band + 1.0f; }

}  // namespace

FabletVolumeStage::FabletVolumeStage(std::unique_ptr<Kernel> volume, int mixtureCapacity,
                                     std::vector<engine::MaterialSlot> composition, NearestUse use,
                                     std::shared_ptr<const NearestSurface> surface,
                                     std::shared_ptr<const NearestAttributes> attributes,
                                     std::unique_ptr<FabletSurfacePhase> displacement, const voxel::VoxelFrame& frame)
    : kernel_(std::move(volume)), capacity_(mixtureCapacity), composition_(std::move(composition)), slots_(0),
      use_(use), surface_(std::move(surface)), attributes_(std::move(attributes)),
      displacement_(std::move(displacement)), frame_(frame) {
  for (engine::MaterialSlot s : composition_) slots_ |= engine::slotBit(s);
  if (!use_.queries) return;
  // The engine voxelizes the displaced surface when the bound is positive
  // (engine/placed_object.cpp); distances must measure to that surface.
  if (displacement_ && displacement_->bound() > 0) {
    nearest_ = std::make_unique<DisplacedNearest>(*displacement_, frame_, DisplacedNearest::kDefaultCacheBytes, use_.exactness);
    // The voxelizer's band and the nearest-surface cache displace the same
    // patches, a few layers apart.
    displacement_->keepDisplacedPatches(kDisplacedPatchBytes);
  } else {
    nearest_ = std::make_unique<NearestCells>(*surface_, frame_, use_.exactness);
  }
}

std::size_t FabletVolumeStage::bytes() const {
  return kernel_->bytes() + (surface_ ? surface_->bytes() : 0) + (displacement_ ? displacement_->bytes() : 0) +
         (nearest_ ? nearest_->bytes() : 0);
}

void FabletVolumeStage::evaluate(const engine::VolumeBatch& batch, engine::MixtureGrid& out) {
  // Cut the spans into chunks of at most the kernel's capacity.
  const std::size_t capacity = kernel_->capacity();
  std::vector<Piece> pieces;
  std::size_t inChunk = 0;
  auto flush = [&] {
    if (batch.cancel) batch.cancel->throwIfCancelled();
    runChunk(batch, pieces, inChunk, out);
    pieces.clear();
    inChunk = 0;
  };
  // A slab goes row by row through all of its layers when one layer's queries
  // would reach more displaced geometry than the patch cache holds, which
  // would then displace it all again for every layer: with no distance band a
  // deep voxel reaches surface far from its layer (the 60 mm MagicPostcard:
  // 129 s in layer order, 21.5 s in row order), and within a band a large
  // print's layer can outgrow it too (the MagicPostcard's 0.35 mm band: 24.4 s
  // in layer order, 8.0 s in row order on Zen 5). Otherwise queries stay near
  // their layer, and layer order measured 6 % faster (Spikes at 6 inches; at 3
  // inches row order took 16.9-20.7 s against 16.6-17.1 s on Zen 1). Alternate
  // layers go through their rows in opposite directions, so a layer starts
  // where the last one ended, among the patches the cache used last (when the
  // 12-inch Spikes still went layer by layer, beyond the cache, each layer in
  // one direction found those it needed first evicted: slices 1-200 displaced
  // 14.5 GB of patches, 8.9 GB in alternate directions, 52.5 -> 42.3 s). Rows in all layers alternate the same way
  // from one call to the next: the MagicPostcard's back face is more than the
  // cache holds, and each call (its one-layer first slab, then the rest; a
  // preview's every slice) reaches all of it (39,199 -> 34,286 patches
  // displaced in its render, far slider jumps 1.85 -> 1.41 s).
  std::vector<std::size_t> order(batch.spans.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const std::int32_t lastLayer = batch.slab.firstLayer + batch.slab.layers - 1;
  if (nearest_ && (!std::isfinite(use_.exactness.band) ||
                   nearest_->layerOutgrowsCache(batch.slab.firstLayer, lastLayer))) {
    const bool down = rowsDown_;
    rowsDown_ = !rowsDown_;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return down ? batch.spans[a].row > batch.spans[b].row : batch.spans[a].row < batch.spans[b].row;
    });
  } else if (nearest_) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const engine::VoxelSpan &p = batch.spans[a], &q = batch.spans[b];
      if (p.layer != q.layer) return p.layer < q.layer;
      return ((batch.slab.firstLayer + p.layer) & 1) ? p.row > q.row : p.row < q.row;
    });
  }
  for (std::size_t s : order) {
    const engine::VoxelSpan& span = batch.spans[s];
    for (std::int32_t x = span.x0; x < span.x1;) {
      const std::int32_t n = static_cast<std::int32_t>(std::min<std::size_t>(span.x1 - x, capacity - inChunk));
      pieces.push_back({s, x, x + n, inChunk});
      inChunk += n;
      x += n;
      if (inChunk == capacity) flush();
    }
  }
  if (inChunk > 0) flush();
}

void FabletVolumeStage::compileAhead() { kernel_->compileAhead(); }

void FabletVolumeStage::fillNearest(const engine::VolumeBatch& batch, const Piece& piece,
                                    tessellate::SurfacePoint* bases) {
  const engine::VoxelSpan& span = batch.spans[piece.span];
  const engine::SlabInfo& slab = batch.slab;
  const std::uint32_t stride = kernel_->elementWords("nearest");
  std::uint32_t* records = kernel_->words("nearest").data();
  std::vector<NearestPoint> hits(piece.x1 - piece.x0);
  const int y = slab.originRow + span.row, z = slab.firstLayer + span.layer;
  nearest_->queryRun({slab.originColumn + piece.x0, y, z}, hits);
  for (std::int32_t x = piece.x0; x < piece.x1; ++x) {
    NearestPoint hit = hits[x - piece.x0];
    if (hit.distance > use_.exactness.band) {
      // Beyond the band: a point straight above the voxel centre (the
      // fablet reads distance() only at the centre, or the band would be
      // unbounded), and @nearest varyings from the first triangle's first
      // corner, which the result does not depend on there either
      // (distance_band.h); whatever point a query gave up on must not show.
      hit.distance = beyondBand(use_.exactness.band);
      hit.point = glm::vec3(frame_.centreMm(slab.originColumn + x, 0), frame_.centreMm(y, 1),
                            frame_.centreMm(z, 2) + hit.distance);
      hit.triangle = 0;
      hit.weights = {1.0f, 0.0f, 0.0f};
    }
    std::uint32_t* r = records + (piece.first + std::size_t(x - piece.x0)) * stride;
    if (use_.distance) {
      r[0] = std::bit_cast<std::uint32_t>(hit.point.x);
      r[1] = std::bit_cast<std::uint32_t>(hit.point.y);
      r[2] = std::bit_cast<std::uint32_t>(hit.point.z);
      // The voxel is one the object owns, so it is inside: distance <= 0.
      r[3] = std::bit_cast<std::uint32_t>(-hit.distance);
    }
    if (attributes_) attributes_->writeMeshAttributes(hit, r);
    if (bases) bases[x - piece.x0] = {hit.triangle, glm::dvec3(hit.weights)};
  }
}

void FabletVolumeStage::runChunk(const engine::VolumeBatch& batch, const std::vector<Piece>& pieces,
                                 std::size_t voxels, engine::MixtureGrid& out) {
  const engine::SlabInfo& slab = batch.slab;
  std::int32_t* items = reinterpret_cast<std::int32_t*>(kernel_->words("items").data());
  const bool nearest = nearest_ != nullptr;
  const bool surfaceOutputs = attributes_ && attributes_->readsSurfaceOutputs();
  const std::uint32_t nearestStride = nearest ? kernel_->elementWords("nearest") : 0;
  std::vector<tessellate::SurfacePoint> bases;
  std::vector<std::uint32_t> outputs;
  // Nearest queries go a group of pieces at a time: what one group's
  // voxels reach (cells, displaced patches) is what the nearest-surface
  // caches must hold at once, so groups bound their memory.
  for (std::size_t g = 0; g < pieces.size();) {
    auto length = [&](std::size_t i) { return std::size_t(pieces[i].x1 - pieces[i].x0); };
    std::size_t end = g + 1, count = length(g);
    if (!nearest) end = pieces.size();
    while (end < pieces.size() && count + length(end) <= kNearestGroup) count += length(end++);
    if (surfaceOutputs) bases.resize(count);
    if (nearest) {
      // One voxel per cell a piece crosses is enough to name the cells.
      std::vector<glm::ivec3> corners;
      for (std::size_t i = g; i < end; ++i) {
        const engine::VoxelSpan& span = batch.spans[pieces[i].span];
        const int y = slab.originRow + span.row, z = slab.firstLayer + span.layer;
        for (std::int32_t x = slab.originColumn + pieces[i].x0, last = slab.originColumn + pieces[i].x1; x < last;
             x = ((x >> OctantGrid::kCellBits) + 1) << OctantGrid::kCellBits)
          corners.push_back({x, y, z});
      }
      nearest_->prepare(corners);
    }
    tbb::parallel_for(g, end, [&](std::size_t i) {
      const Piece& piece = pieces[i];
      const engine::VoxelSpan& span = batch.spans[piece.span];
      for (std::int32_t x = piece.x0; x < piece.x1; ++x) {
        std::int32_t* item = items + 4 * (piece.first + std::size_t(x - piece.x0));
        item[0] = slab.originColumn + x;
        item[1] = slab.originRow + span.row;
        item[2] = slab.firstLayer + span.layer;
        item[3] = 0;
      }
      if (nearest) fillNearest(batch, piece, surfaceOutputs ? bases.data() + (piece.first - pieces[g].first) : nullptr);
    });
    if (surfaceOutputs) {
      // @Surface at each voxel's nearest base point, a group at a time.
      const std::uint32_t stride = displacement_->outputStride();
      outputs.resize(count * stride);
      displacement_->outputs(std::span(bases).first(count), outputs);
      std::uint32_t* records = kernel_->words("nearest").data() + pieces[g].first * nearestStride;
      tbb::parallel_for(std::size_t(0), count, [&](std::size_t i) {
        attributes_->writeSurfaceOutputs(outputs.data() + i * stride, records + i * nearestStride);
      });
    }
    g = end;
  }

  // voxelCenter = origin + (voxelIndex + 0.5) * voxelSize with the global
  // voxel index: the lattice origin is the build volume's corner.
  float push[(openfl::abi::kVolumePushBytes - gpu::kDispatchHeaderBytes) / 4] = {};
  const std::size_t sizeAt = (openfl::abi::kVolumeVoxelSizeOffset - gpu::kDispatchHeaderBytes) / 4;
  for (int a = 0; a < 3; ++a) push[sizeAt + a] = static_cast<float>(frame_.voxelSizeMm[a]);
  kernel_->run(static_cast<std::uint32_t>(voxels), std::as_bytes(std::span(push)));
  readCompositions(batch, pieces, out);
}

void FabletVolumeStage::readCompositions(const engine::VolumeBatch& batch, const std::vector<Piece>& pieces,
                                         engine::MixtureGrid& out) {
  const engine::SlabInfo& slab = batch.slab;
  const float* amounts = reinterpret_cast<const float*>(kernel_->words("output").data());
  const std::size_t k = composition_.size();
  // The first voxel of the chunk given too many materials, if any.
  std::atomic<std::size_t> overfull = SIZE_MAX;
  tbb::parallel_for(std::size_t(0), pieces.size(), [&](std::size_t i) {
    const Piece& piece = pieces[i];
    const engine::VoxelSpan& span = batch.spans[piece.span];
    const std::size_t first = slab.index(span.layer, span.row, 0);
    const float* a = amounts + k * piece.first;
    if (k == 2) {
      // setTwo drops an amount <= 0 (or NaN) as the general path does.
      const engine::MaterialSlot s0 = composition_[0], s1 = composition_[1];
      for (std::int32_t x = piece.x0; x < piece.x1; ++x, a += 2) out.setTwo(first + x, s0, a[0], s1, a[1]);
      return;
    }
    // The materials present (amount > 0; NaN is not), in the fablet's
    // order, as the grid takes them.
    engine::MaterialSlot slots[openfl::abi::kMaxMixtureEntries];
    float present[openfl::abi::kMaxMixtureEntries];
    for (std::int32_t x = piece.x0; x < piece.x1; ++x, a += k) {
      std::size_t n = 0;
      for (std::size_t e = 0; e < k; ++e) {
        if (!(a[e] > 0)) continue;
        if (n == openfl::abi::kMaxMixtureEntries) {
          std::size_t element = piece.first + std::size_t(x - piece.x0), seen = overfull.load();
          while (element < seen && !overfull.compare_exchange_weak(seen, element)) {
          }
          return;
        }
        slots[n] = composition_[e];
        present[n++] = a[e];
      }
      out.set(first + x, std::span(slots, n), std::span(present, n));
    }
  });
  if (overfull != SIZE_MAX) kernel_->failTooManyMaterials(static_cast<std::uint32_t>(overfull.load()));
}

}  // namespace openfab::fablet
