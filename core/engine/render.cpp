#include "core/engine/render.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/common/error.h"
#include "core/dither/dither_quality.h"
#include "core/dither/ditherer.h"
#include "core/support/support_map.h"
#include "core/voxel/parity_voxelizer.h"

namespace openfab::engine {
namespace {

using Clock = std::chrono::steady_clock;

// The slab working size planSlabs aims at when the budget allows.
constexpr std::size_t kWorkingSetBytes = std::size_t(256) << 20;

// Micro geometry the displaced bands free before a slab's steps hand the
// allocator's free pages back (see processSlab).
constexpr std::size_t kBandTrimBytes = std::size_t(16) << 20;

// An object of the working set, with its sweep over the z-sorted triangles.
struct ActiveObject {
  PlacedObject* object;
  int rank;                             // place in priority order: the voxelizer claims voxels in this order
  std::size_t nextTriangle = 0;         // first triangle not yet swept in
  std::vector<std::uint32_t> triangles; // those that can cut this slab
  // A displaced surface makes the micro triangles of a band itself, in
  // pieces, valid until the band is finished.
  const std::vector<const voxel::FixedMesh*>* pieces = nullptr;

  void sweep(int firstLayer, int lastLayer) {
    if (object->displaced) {
      pieces = &object->displaced->trianglesFor(firstLayer, lastLayer);
      return;
    }
    auto& tris = object->triangles;
    std::erase_if(triangles, [&](std::uint32_t t) { return tris[t].lastLayer < firstLayer; });
    while (nextTriangle < tris.size() && tris[nextTriangle].firstLayer <= lastLayer) {
      if (tris[nextTriangle].lastLayer >= firstLayer) triangles.push_back(static_cast<std::uint32_t>(nextTriangle));
      ++nextTriangle;
    }
  }
};

// Per-thread scratch for voxelizing one layer.
struct LayerScratch {
  std::vector<voxel::Crossing> crossings;
  std::vector<voxel::Run> runs;
  std::int64_t openRows = 0;
};

}  // namespace

// A print placed once: objects, extent, support map and the stages with
// their caches. Each render() streams one range of layers with its own
// ditherer, buffers and sink, so what it outputs does not depend on the
// ranges rendered before.
class PrintSession::Impl {
 public:
  Impl(const world::FabWorld& world, const RenderOptions& options, MemoryLedger& ledger)
      : world_(world), options_(options), ledger_(ledger), start_(Clock::now()), frame_(frameOf(world.printer)),
        arena_(std::max(options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency()), 1)) {
    arena_.execute([&] { place(); });
    options_.cancel = nullptr;  // each render() brings its own
  }

  int layerCount() const { return static_cast<int>(extent_.layerCount()); }
  Clock::time_point opened() const { return start_; }

  // Times count from `since`.
  output::RenderStats render(std::optional<std::pair<int, int>> layers, output::SliceSink& sink,
                             const CancelToken* cancel, Clock::time_point since) {
    return arena_.execute([&] { return stream(layers, sink, cancel, since); });
  }

 private:
  std::string label() const { return world_.file.empty() ? "fab world" : world_.file.string(); }

  void place() {
    objects_ = placeObjects(world_, frame_, options_.stages, options_.cancel);
    if (objects_.size() > 0xfffe) throw InputError(label(), "more than 65534 object parts");
    for (const auto& o : objects_) ledger_.add(o.bytes());
    extent_ = printExtent(objects_);
    if (extent_.voxels.empty()) throw InputError(label(), "the print is empty: no object covers a voxel centre");
    // The stages of the first layer's objects compile their kernels beside
    // the support pass (lavapipe compiles at the first dispatch, 140 ms
    // for the Amber's): the 12-inch amber's first slice, compiled fresh,
    // came 45-125 ms sooner (three alternating pairs). Only theirs, since
    // compiling a kernel the first slab does not run took that core from
    // the work before it.
    for (auto& o : objects_)
      if (o.bounds.layerLo == extent_.voxels.layerLo) o.stage->compileAhead();

    slab_.columns = extent_.voxels.colHi - extent_.voxels.colLo;
    slab_.rows = extent_.voxels.rowHi - extent_.voxels.rowLo;
    slab_.originColumn = extent_.voxels.colLo;
    slab_.originRow = extent_.voxels.rowLo;
    slab_.frame = frame_;

    capacity_ = 1;
    for (const auto& o : objects_) capacity_ = std::max(capacity_, o.stage->maxMaterials());
    if (capacity_ > kMaxMaterialsPerVoxel)
      throw InputError(label(), "a stage produces more than 16 materials per voxel");

    // Support (thesis §6.1): the depth map is computed before streaming,
    // since support below an overhang is printed long before the overhang.
    const bool support = options_.support.value_or(world_.render.support) && world_.printer.supportMaterialId;
    if (support) {
      if (layerCount() > support::SupportMap::kMaxLayers)
        throw InputError(label(), "render.support: the print is " + std::to_string(layerCount()) +
                                      " layers tall; support is computed for at most " +
                                      std::to_string(support::SupportMap::kMaxLayers) + " layers");
      support_ = std::make_unique<support::SupportMap>(
          frame_, support::ColumnWindow{slab_.originColumn, slab_.originColumn + slab_.columns, slab_.originRow,
                                        slab_.originRow + slab_.rows});
      addSupportGeometry();
      supportSlot_ = static_cast<std::uint8_t>(world_.printer.slotOf(*world_.printer.supportMaterialId));
      ledger_.add(support_->bytes());
    }
  }

  output::RenderStats stream(std::optional<std::pair<int, int>> layers, output::SliceSink& sink,
                             const CancelToken* cancel, Clock::time_point start) {
    cancel_ = cancel;
    const int layerCount = this->layerCount();
    int first = 0, last = layerCount - 1;
    if (layers) {
      first = layers->first;
      last = layers->second;
      if (first < 0 || last >= layerCount || first > last)
        throw InputError("--slices", "range " + std::to_string(first + 1) + ":" + std::to_string(last + 1) +
                                         " is outside the print's slices 1:" + std::to_string(layerCount));
    }
    // Displaced surfaces stream their bands bottom up from where this
    // range starts.
    for (auto& o : objects_)
      if (o.displaced) o.displaced = std::make_unique<DisplacedSurface>(*o.stage->surfacePhase(), frame_, cancel);
    trackCacheBytes({});
    for (LayerScratch& s : scratch_) s.openRows = 0;

    const std::string ditherName = options_.dither.empty() ? world_.render.dither : options_.dither;
    ditherer_ = dither::makeDitherer(ditherName, world_);
    quality_ = dither::DitherQuality();

    const std::size_t layerVoxels = std::size_t(slab_.columns) * slab_.rows;
    const int threads = tbb::this_task_arena::max_concurrency();
    // What the ditherer holds whatever the slab height (an error plane, a
    // layer of tiles) is counted once; what grows with it, per layer.
    const std::size_t ditherFixed = ditherer_->bytesFor({slab_.columns, slab_.rows, 0, 0});
    const std::size_t ditherPerLayer = ditherer_->bytesFor({slab_.columns, slab_.rows, 1, 0}) - ditherFixed;
    const std::size_t bytesPerLayer = layerVoxels * (MixtureGrid::bytesPerVoxel(capacity_) + 1) + ditherPerLayer;
    plan_ = planSlabs(options_.memoryBudgetBytes, ditherFixed, bytesPerLayer, last - first + 1, threads);
    layerMultiple_ = ditherer_->layerMultiple();

    output::PrintInfo info;
    info.jobName = options_.jobName;
    info.printer = world_.printer;
    info.width = slab_.columns;
    info.height = slab_.rows;
    info.layerCount = layerCount;
    info.firstLayer = first;
    info.lastLayer = last;
    info.originVoxel[0] = slab_.originColumn;
    info.originVoxel[1] = slab_.originRow;
    if (support_) info.supportHeights = support_->heights();
    sink.begin(info);
    const int resumeAt = sink.resumeFromLayer();
    if (resumeAt > first) first = std::min(resumeAt, last + 1);

    const int maxSlab = std::max({plan_.firstSlabLayers, plan_.slabLayers, layerMultiple_});
    mixtures_ = MixtureGrid(layerVoxels * maxSlab, capacity_);
    // The stages write every voxel of the grid, so their slots are all it holds.
    std::uint64_t possible = 0;
    for (const auto& o : objects_) possible |= o.stage->possibleSlots();
    mixtures_.setPossibleSlots(possible);
    slots_.assign(layerVoxels * maxSlab, 0);
    // The range's buffers go when it ends, however it ends; the session
    // keeps only what it placed. The ledger holds the layers in use (see
    // holdLayers) and what the ditherer keeps whatever the slab height.
    heldLayers_ = maxSlab;
    ditherFixed_ = ditherFixed;
    ledger_.add(plan_.bytesPerLayer * maxSlab + ditherFixed);
    struct Held {
      Impl& impl;
      ~Held() {
        impl.ledger_.release(impl.plan_.bytesPerLayer * impl.heldLayers_ + impl.ditherFixed_);
        impl.heldLayers_ = 0;
      }
    } held{*this};

    output::RenderStats stats;
    stats.threads = threads;
    std::vector<std::size_t> queue(objects_.size());  // z-sorted object indices
    for (std::size_t i = 0; i < queue.size(); ++i) queue[i] = i;
    std::stable_sort(queue.begin(), queue.end(),
                     [&](auto a, auto b) { return objects_[a].bounds.layerLo < objects_[b].bounds.layerLo; });
    std::size_t nextQueued = 0;
    std::vector<ActiveObject> working;

    const int total = last - first + 1;
    int done = 0;
    for (int layer = first; layer <= last;) {
      if (cancel_) cancel_->throwIfCancelled();
      const int planned = slabHeight(layer, done == 0 ? plan_.firstSlabLayers : plan_.slabLayers, last);
      slab_.firstLayer = layer;
      slab_.layers = planned;
      mixtures_.resize(layerVoxels * planned);
      const int slabLast = layer + planned - 1;

      // Working set: bring in objects the slab reaches, drop finished ones.
      while (nextQueued < queue.size() && objects_[queue[nextQueued]].bounds.layerLo <= slabLast) {
        const std::size_t k = queue[nextQueued++];
        working.push_back({&objects_[k], static_cast<int>(k), 0, {}});
      }
      std::erase_if(working, [&](const ActiveObject& a) { return a.object->bounds.layerHi <= layer; });
      std::sort(working.begin(), working.end(), [](const auto& a, const auto& b) { return a.rank < b.rank; });
      for (auto& a : working)
        if (!a.object->displaced) a.sweep(layer, slabLast);

      processSlab(working);
      const int height = slab_.layers;  // fewer than planned where the room went to a band
      if (cancel_) cancel_->throwIfCancelled();

      std::vector<output::Slice> slices(height);
      for (int z = 0; z < height; ++z)
        slices[z] = {layer + z, std::span<const std::uint8_t>(slots_.data() + z * layerVoxels, layerVoxels)};
      sink.consume(slices);
      // The first slice is delivered with the first slab's files: one layer
      // (plan_.firstSlabLayers), unless the ditherer needs several at once.
      if (done == 0) stats.firstSliceSeconds = seconds(start);
      // The report reads the slab after the slices went out: it is not
      // needed to print them. Support filled only void voxels, which it
      // skips, so it sees the dithered materials.
      if (options_.qualityReport)
        quality_.addSlab(mixtures_, {slab_.columns, slab_.rows, height, layer},
                         std::span<const std::uint8_t>(slots_.data(), layerVoxels * height));

      // What the slab's transients freed goes back before the next slab,
      // so it does not add to that slab's peak (a few ms a slab).
      returnFreeMemory();
      bandFreed_ = 0;

      done += height;
      layer += height;
      stats.voxelsProcessed += std::int64_t(layerVoxels) * height;
      if (options_.progress) options_.progress({done, total, stats.voxelsProcessed, seconds(start)});
    }
    if (options_.qualityReport) {
      quality_.finish();
      stats.ditherQuality = quality_.toJson();
    }
    stats.wallSeconds = seconds(start);
    for (const LayerScratch& s : scratch_) stats.openRows += s.openRows;
    for (const auto& o : objects_)
      if (o.displaced) stats.clampedDisplacements += o.displaced->clampedPoints();
    // The slab's buffers go before the sink finishes: its last files (at
    // 12 inches a 26 MB support map to encode) need none of them.
    holdLayers(0);
    mixtures_ = MixtureGrid();
    slots_ = {};
    stats.peakEngineBytes = ledger_.peak();
    stats.peakResidentBytes = peakResidentBytes();
    sink.finish(stats);
    return stats;
  }

  // The planned height, cut to end at a multiple of the ditherer's layer
  // multiple (3D tiles), or grown to the first such layer when the plan is
  // shorter than that.
  int slabHeight(int layer, int planned, int last) const {
    int end = std::min(layer + planned, last + 1);  // exclusive
    if (layerMultiple_ > 1 && end <= last) {
      const int m = layerMultiple_;
      end = std::max(end / m * m, (layer / m + 1) * m);
      end = std::min(end, last + 1);
    }
    return end - layer;
  }

  static double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  // Rasterizes what will be printed into the support map: the mesh of
  // every undisplaced object, then the displaced micro triangles of the
  // others, from the highest patch down, skipping patches that lie under
  // columns already topped above them (a displaced insect inside amber
  // costs nothing here).
  void addSupportGeometry() {
    std::vector<bool> displaced(world_.objects.size(), false);
    for (const auto& o : objects_)
      if (o.displaced) displaced[o.objectIndex] = true;
    constexpr std::size_t kBatch = std::size_t(1) << 16;
    std::vector<std::array<glm::dvec3, 3>> batch;
    for (std::size_t i = 0; i < world_.objects.size(); ++i) {
      if (displaced[i]) continue;
      const auto& mesh = *world_.shapes[world_.objects[i].shape].mesh;
      const std::vector<glm::dvec3> moved = world_.placedPositions(world_.objects[i]);
      for (std::size_t first = 0; first < mesh.triangles.size(); first += kBatch) {
        batch.clear();
        for (std::size_t t = first; t < std::min(first + kBatch, mesh.triangles.size()); ++t)
          batch.push_back({moved[mesh.triangles[t][0]], moved[mesh.triangles[t][1]], moved[mesh.triangles[t][2]]});
        support_->addTriangles(batch);
      }
    }
    for (const auto& o : objects_)
      if (o.displaced)
        o.displaced->forEachTriangleFromAbove(
            [&](const geometry::Box3& reach) { return support_->couldRaise(reach.lo, reach.hi); },
            [&](DisplacedSurface::TriangleBatch b) { support_->addTriangles(b); });
  }

  // Volume stages (kernel buffers, nearest-surface caches), the displaced
  // surfaces of the working set and the quality report's windows (made by
  // its first slab) change size slab by slab.
  void trackCacheBytes(const std::vector<ActiveObject>& working) {
    std::size_t bytes = quality_.bytes();
    for (const auto& o : objects_) bytes += o.stage->bytes();
    for (const auto& a : working)
      if (a.object->displaced) bytes += a.object->displaced->bytes();
    // By the change, so the peak never counts old and new sizes together.
    if (bytes > cacheBytes_) ledger_.add(bytes - cacheBytes_);
    else ledger_.release(cacheBytes_ - bytes);
    cacheBytes_ = bytes;
  }

  // How many of the slab's layers fit beside what follows the print's
  // area rather than its height: the displaced bands swept so far, the
  // support map and the quality report. They share the working size with
  // the slab, so at 12 inches a band of a flat part (the insect's wings:
  // 100 MB of micro geometry and waiting pieces) takes a layer's room
  // rather than adding to it; the stages' kernels and nearest-surface
  // caches have fixed sizes of their own. Everything the ledger holds stays
  // within the budget. A ditherer that needs whole tiles of layers keeps
  // its slabs.
  int layersThatFit(const std::vector<ActiveObject>& working) const {
    if (layerMultiple_ > 1) return slab_.layers;
    std::size_t area = quality_.bytes() + (support_ ? support_->bytes() : 0);
    for (const auto& a : working)
      if (a.object->displaced) area += a.object->displaced->bytes();
    const std::size_t slab = plan_.bytesPerLayer * heldLayers_ + ditherFixed_;
    const std::size_t others = ledger_.current() - std::min(ledger_.current(), slab);
    const auto room = [](std::size_t total, std::size_t used) { return total > used ? total - used : 0; };
    const std::size_t bytes =
        std::min(room(plan_.targetBytes, area), room(options_.memoryBudgetBytes, others + ditherFixed_));
    int fit = static_cast<int>(std::min<std::size_t>(bytes / plan_.bytesPerLayer, slab_.layers));
    const int threads = tbb::this_task_arena::max_concurrency();
    if (fit < slab_.layers && fit > threads) fit -= fit % threads;
    return std::max(fit, 1);
  }

  // The slab buffers' first n layers are in use. Layers beyond them give
  // their pages back, so a slab cut short for a band really is smaller, and
  // the ledger holds only the layers in use.
  void holdLayers(int n) {
    const std::size_t layerVoxels = std::size_t(slab_.columns) * slab_.rows;
    if (n < heldLayers_) {
      mixtures_.releaseFrom(layerVoxels * n);
      releasePages(slots_.data() + layerVoxels * n, slots_.size() - layerVoxels * n);
      ledger_.release(plan_.bytesPerLayer * std::size_t(heldLayers_ - n));
    } else {
      ledger_.add(plan_.bytesPerLayer * std::size_t(n - heldLayers_));
    }
    heldLayers_ = n;
  }

  // Voxelizes the slab's layers in parallel, then runs the volume stages
  // and the ditherer over the whole slab. A slab with a displaced band may
  // end early (layersThatFit): slab_.layers is what it kept.
  void processSlab(std::vector<ActiveObject>& working) {
    const std::size_t layerVoxels = std::size_t(slab_.columns) * slab_.rows;
    // spans[layer][k]: voxels of working[k] in that layer.
    std::vector<std::vector<std::vector<VoxelSpan>>> spans(slab_.layers,
                                                           std::vector<std::vector<VoxelSpan>>(working.size()));
    // Displaced surfaces make their micro triangles a few layers at a
    // time, so their memory follows a thin band of the print, not the slab
    // (a flat object can have millions of micro triangles per layer).
    const bool displaced = std::any_of(working.begin(), working.end(), [](const auto& a) { return a.object->displaced != nullptr; });
    const int step = displaced ? std::max(2 * tbb::this_task_arena::max_concurrency(), 4) : slab_.layers;
    // Where slabs are a layer per thread (13 M-voxel layers at 12 inches),
    // one sweep can bring a band larger than a layer (the insect's wings:
    // 34 -> 127 MB), so the slab holds only its first layer until the sweep
    // says how many fit; elsewhere the pages stay, as touching them again
    // each slab would cost more than it saves.
    if (displaced && plan_.slabLayers <= tbb::this_task_arena::max_concurrency()) holdLayers(std::min(heldLayers_, 1));
    for (int z0 = 0; z0 < slab_.layers; z0 += step) {
      int z1 = std::min(z0 + step, slab_.layers);
      for (auto& a : working)
        if (a.object->displaced) a.sweep(slab_.firstLayer + z0, slab_.firstLayer + z1 - 1);
      trackCacheBytes(working);
      // A slab ends early when what the sweep brought leaves no room for its
      // other layers: at least one layer of this step is voxelized, and the
      // band goes on from the next slab's first layer. (Without a band, the
      // plan already left the room.)
      if (displaced) {
        slab_.layers = std::clamp(layersThatFit(working), z0 + 1, slab_.layers);
        z1 = std::min(z1, slab_.layers);
        mixtures_.resize(layerVoxels * slab_.layers);
      }
      holdLayers(slab_.layers);
      tbb::parallel_for(z0, z1, [&](int z) {
        // A cancel skips the rest of the slab; run() throws before output.
        if (cancel_ && cancel_->cancelled()) return;
        LayerScratch& s = scratch_.local();
        mixtures_.clear(z * layerVoxels, (z + 1) * layerVoxels);
        voxelizeLayer(working, z, s, spans[z]);
      }, tbb::simple_partitioner());
      for (auto& a : working)
        if (a.object->displaced) bandFreed_ += a.object->displaced->finishBand(slab_.firstLayer + z1 - 1);
      // The band's passed patches were freed among those it keeps, in
      // blocks too small for the allocator to give back on its own. Handed
      // back, the pages do not sit beside the next step's layers: on the
      // 12-inch insect's wings they were 50 MB of the slab's peak. A trim
      // walks the whole heap and the pages fault in again when reused, so
      // it waits until the bands have freed kBandTrimBytes: trimming every
      // step was 1.3 % of the 3-inch Spikes, on one thread.
      if (bandFreed_ >= kBandTrimBytes) {
        returnFreeMemory();
        bandFreed_ = 0;
      }
    }

    for (std::size_t k = 0; k < working.size(); ++k) {
      std::vector<VoxelSpan> batch;
      for (int z = 0; z < slab_.layers; ++z) batch.insert(batch.end(), spans[z][k].begin(), spans[z][k].end());
      if (!batch.empty()) working[k].object->stage->evaluate({slab_, batch, cancel_}, mixtures_);
    }
    if (cancel_) cancel_->throwIfCancelled();
    trackCacheBytes(working);
    const dither::SlabShape shape{slab_.columns, slab_.rows, slab_.layers, slab_.firstLayer};
    const std::span<std::uint8_t> slots(slots_.data(), layerVoxels * slab_.layers);
    ditherer_->ditherSlab(mixtures_, shape, slots);
    if (support_)
      tbb::parallel_for(0, slab_.layers, [&](int z) {
        support_->fillLayer(slab_.firstLayer + z, std::span<std::uint8_t>(slots_.data() + z * layerVoxels, layerVoxels),
                            supportSlot_);
      });
  }

  void voxelizeLayer(const std::vector<ActiveObject>& working, int z, LayerScratch& s,
                     std::vector<std::vector<VoxelSpan>>& out) {
    const std::size_t layerVoxels = std::size_t(slab_.columns) * slab_.rows;
    // Which voxels an object has claimed: the layer's output slots, free
    // until the ditherer writes every one of them, serve as the flags (a
    // layer-sized buffer per thread less).
    std::uint8_t* claimed = slots_.data() + std::size_t(z) * layerVoxels;
    std::fill(claimed, claimed + layerVoxels, std::uint8_t(0));
    const voxel::LayerWindow window{slab_.firstLayer + z, slab_.originRow, slab_.originRow + slab_.rows,
                                    slab_.originColumn, slab_.originColumn + slab_.columns};
    for (std::size_t k = 0; k < working.size(); ++k) {
      const ActiveObject& a = working[k];
      if (window.layer < a.object->bounds.layerLo || window.layer >= a.object->bounds.layerHi) continue;
      s.crossings.clear();
      s.runs.clear();
      if (a.pieces) {
        for (const voxel::FixedMesh* piece : *a.pieces)
          if (piece->firstLayer() <= window.layer && window.layer <= piece->lastLayer())
            voxel::collectCrossings(*piece, window, s.crossings);
      } else {
        voxel::collectCrossings(a.object->triangles, a.triangles, window, s.crossings);
      }
      voxel::crossingsToRuns(s.crossings, window, s.runs, s.openRows);
      // Priority: claim only voxels no earlier (higher-priority) object owns.
      for (const voxel::Run& r : s.runs) {
        const std::int32_t row = r.row - slab_.originRow;
        std::uint8_t* taken = claimed + std::size_t(row) * slab_.columns;
        std::int32_t x = r.x0 - slab_.originColumn;
        const std::int32_t end = r.x1 - slab_.originColumn;
        while (x < end) {
          while (x < end && taken[x]) ++x;
          const std::int32_t begin = x;
          while (x < end && !taken[x]) taken[x++] = 1;
          if (x > begin) out[k].push_back({z, row, begin, x});
        }
      }
    }
  }

  const world::FabWorld& world_;
  RenderOptions options_;
  MemoryLedger& ledger_;
  Clock::time_point start_;
  voxel::VoxelFrame frame_;
  tbb::task_arena arena_;
  // Placed once.
  std::vector<PlacedObject> objects_;
  PrintExtent extent_;
  int capacity_ = 1;
  std::unique_ptr<support::SupportMap> support_;
  std::uint8_t supportSlot_ = 0;
  // Per render().
  const CancelToken* cancel_ = nullptr;
  SlabInfo slab_;
  SlabPlan plan_;
  int layerMultiple_ = 1;
  std::unique_ptr<dither::Ditherer> ditherer_;
  dither::DitherQuality quality_;
  std::size_t cacheBytes_ = 0;
  std::size_t bandFreed_ = 0;  // by displaced bands since the last trim
  int heldLayers_ = 0;          // slab layers the ledger holds (holdLayers)
  std::size_t ditherFixed_ = 0;  // what the ditherer holds whatever the slab height
  MixtureGrid mixtures_;
  std::vector<std::uint8_t> slots_;
  tbb::enumerable_thread_specific<LayerScratch> scratch_;
};

PrintExtent printExtent(const std::vector<PlacedObject>& objects) {
  PrintExtent e;
  bool any = false;
  for (const auto& o : objects) {
    if (o.bounds.empty()) continue;
    if (!any) {
      e.voxels = o.bounds;
      any = true;
      continue;
    }
    e.voxels.colLo = std::min(e.voxels.colLo, o.bounds.colLo);
    e.voxels.colHi = std::max(e.voxels.colHi, o.bounds.colHi);
    e.voxels.rowLo = std::min(e.voxels.rowLo, o.bounds.rowLo);
    e.voxels.rowHi = std::max(e.voxels.rowHi, o.bounds.rowHi);
    e.voxels.layerHi = std::max(e.voxels.layerHi, o.bounds.layerHi);
  }
  // Slices start at the build plate, whatever the lowest object.
  e.voxels.layerLo = 0;
  return e;
}

SlabPlan planSlabs(std::size_t totalBudgetBytes, std::size_t fixedBytes, std::size_t bytesPerLayer, int layerCount,
                   int threads) {
  SlabPlan plan;
  plan.bytesPerLayer = bytesPerLayer;
  if (fixedBytes + bytesPerLayer > totalBudgetBytes)
    throw InputError("--memory-budget", "a budget of " + std::to_string(totalBudgetBytes >> 20) +
                                            " MB cannot hold one layer (needs about " +
                                            std::to_string(((fixedBytes + bytesPerLayer) >> 20) + 1) + " MB)");
  const std::size_t budgetBytes = totalBudgetBytes - fixedBytes;
  // Slabs aim at a fixed working size rather than the whole budget: beyond
  // a few layers per thread, taller slabs buy no throughput (layers are the
  // unit of parallel work) but cost time to allocate and touch, and a fixed
  // size keeps memory flat whatever the print's footprint. A large
  // footprint still gets a layer per thread, as the voxelizer and the
  // ditherer run layers in parallel (two per thread cost the 12-inch
  // insect in amber 280 MB more for 0-6 % less time). The budget is the
  // ceiling.
  const std::size_t perThread = std::size_t(std::max(threads, 1)) * bytesPerLayer;
  const std::size_t target = std::min(budgetBytes, std::max(kWorkingSetBytes, perThread));
  plan.slabLayers = static_cast<int>(std::clamp<std::size_t>(target / bytesPerLayer, 1, std::max(layerCount, 1)));
  // Whole layers per thread: with 3 layers on 2 threads, one thread
  // voxelizes and dithers two while the other waits (20 % slower on the
  // 12-inch Spikes).
  if (plan.slabLayers > threads) plan.slabLayers -= plan.slabLayers % std::max(threads, 1);
  // The first slice alone: a second layer would double its volume phase
  // and gain nothing, since dithering a layer is serial.
  plan.firstSlabLayers = 1;
  plan.targetBytes = target;
  return plan;
}

PrintSession::PrintSession(const world::FabWorld& world, const RenderOptions& options, MemoryLedger* ledger)
    : ownLedger_(ledger ? nullptr : std::make_unique<MemoryLedger>()),
      impl_(std::make_unique<Impl>(world, options, ledger ? *ledger : *ownLedger_)) {}

PrintSession::~PrintSession() = default;

int PrintSession::layerCount() const { return impl_->layerCount(); }

output::RenderStats PrintSession::render(std::optional<std::pair<int, int>> layers, output::SliceSink& sink,
                                         const CancelToken* cancel) {
  return impl_->render(layers, sink, cancel, Clock::now());
}

output::RenderStats render(const world::FabWorld& world, const RenderOptions& options, output::SliceSink& sink,
                           MemoryLedger* ledger) {
  PrintSession session(world, options, ledger);
  // A whole render's times count its placement.
  return session.impl_->render(options.layers, sink, options.cancel,
                               options.startedAt.value_or(session.impl_->opened()));
}

}  // namespace openfab::engine
