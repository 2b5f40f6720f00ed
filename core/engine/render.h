#pragma once
// The streaming fabricator (thesis chapter 6):
//
//   place objects (bounds, z-sort, priority order)
//   foreach slab, in printer order (bottom up):
//     update the working set of objects overlapping the slab
//     foreach layer of the slab, in parallel:
//       foreach object, highest priority first: voxelize by parity, keeping
//       only voxels no higher-priority object took
//     volume phase: each object's stage fills the mixtures of its voxels
//     dither mixtures to one material per voxel
//     hand the slab's layers to the output sink
//
// Slab height follows from the memory budget; memory does not grow with the
// print's height.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/common/cancel.h"
#include "core/common/memory.h"
#include "core/engine/placed_object.h"
#include "core/output/slice_sink.h"
#include "core/world/fab_world.h"

namespace openfab::engine {

struct Progress {
  int layersDone = 0;   // of this run (resumed layers excluded)
  int layersTotal = 0;
  std::int64_t voxelsDone = 0;
  double seconds = 0;
};

struct RenderOptions {
  std::size_t memoryBudgetBytes = std::size_t(1024) << 20;
  // 0-based inclusive layer range to render; all layers when unset.
  std::optional<std::pair<int, int>> layers;
  std::string dither;  // empty: the world's render.dither
  std::optional<bool> support;  // unset: the world's render.support
  int threads = 0;     // 0: all hardware threads
  const CancelToken* cancel = nullptr;
  std::function<void(const Progress&)> progress;
  StageFactory stages = makeConstantStage;
  // The dither quality report (RenderStats::ditherQuality); a slice
  // preview, which shows no report, skips its cost.
  bool qualityReport = true;
  std::string jobName = "slice";
  // When the job began, before its world was read: render()'s times count
  // from it, so the time to the first slice is the thesis's startup time,
  // from the command to the first slice delivered to the sink. Unset: from
  // when the print was opened (placement counts, reading the world not).
  std::optional<std::chrono::steady_clock::time_point> startedAt;
};

// The print's extent on the voxel lattice: x/y window over all objects and
// layers from the build plate (layer 0) to the top of the highest object.
struct PrintExtent {
  VoxelBounds voxels;
  std::int64_t layerCount() const { return voxels.layerHi; }
};
PrintExtent printExtent(const std::vector<PlacedObject>& objects);

// Renders `world` into `sink`. Throws InputError for bad input (including a
// budget too small for one layer) and CancelledError when cancelled.
output::RenderStats render(const world::FabWorld& world, const RenderOptions& options, output::SliceSink& sink,
                           MemoryLedger* ledger = nullptr);

// A print placed once and rendered a range of layers at a time, as the
// Studio's slice preview does: placement (stages, displaced boxes), the
// print's extent and the support map are made when the session opens, and
// the stages keep their caches (nearest-surface cells, displaced patches)
// from one range to the next. Each range streams from its first layer with
// a fresh ditherer and buffers, so its bytes are those of the same range
// rendered alone, whatever was rendered before. `options.layers`,
// `cancel` and `progress`' totals are per range; the rest are the session's.
// One render() at a time.
class PrintSession {
 public:
  // Throws as render() does for bad input; `options.cancel` cancels the
  // placement. `world` must outlive the session.
  PrintSession(const world::FabWorld& world, const RenderOptions& options, MemoryLedger* ledger = nullptr);
  ~PrintSession();
  PrintSession(const PrintSession&) = delete;
  PrintSession& operator=(const PrintSession&) = delete;

  int layerCount() const;
  // Renders layers [first, second] (all when unset) into `sink`.
  output::RenderStats render(std::optional<std::pair<int, int>> layers, output::SliceSink& sink,
                             const CancelToken* cancel = nullptr);

 private:
  class Impl;
  friend output::RenderStats render(const world::FabWorld&, const RenderOptions&, output::SliceSink&, MemoryLedger*);
  std::unique_ptr<MemoryLedger> ownLedger_;  // when the caller gives none
  std::unique_ptr<Impl> impl_;
};

// Plan of slab heights: the first slab is one layer so the first slice
// comes out quickly; the rest hold a fixed working size (256 MB, or one
// layer per thread if more), never more than the budget.
struct SlabPlan {
  int firstSlabLayers = 1;
  int slabLayers = 1;
  std::size_t bytesPerLayer = 0;
  // The working size slabs aim at, within the budget.
  std::size_t targetBytes = 0;
};
// `fixedBytes` is memory the slabs share the budget with (per-thread scratch).
SlabPlan planSlabs(std::size_t totalBudgetBytes, std::size_t fixedBytes, std::size_t bytesPerLayer, int layerCount,
                   int threads);

}  // namespace openfab::engine
