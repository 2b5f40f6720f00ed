#pragma once
// The output sink: the engine hands every finished slab to a SliceSink, in
// printer order (bottom layer first), as soon as the slab is dithered. Sinks
// stream: they write what they receive and keep no more than a slab.
//
// Backends (PNG stack, mask-projection packages, per-material meshes, ...)
// implement this interface; the engine knows none of them.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/world/printer.h"

namespace openfab::output {

// What a sink needs to know about the print before the first slice.
struct PrintInfo {
  std::string jobName;         // file stem for slice names
  world::Printer printer;      // resolution, palette (slot k = materials[k-1])
  int width = 0;               // voxels along x per slice
  int height = 0;              // voxels along y per slice
  int layerCount = 0;          // layers in the whole print
  int firstLayer = 0;          // first layer rendered (0-based; --slices)
  int lastLayer = 0;           // last layer rendered, inclusive
  std::int64_t originVoxel[3] = {0, 0, 0};  // slice (0,0) in build-volume voxels
  // Support height map, width x height: each column's highest populated
  // layer + 1 (0: none). Empty when the print has no support.
  std::span<const std::uint16_t> supportHeights;
};

// One layer of palette slots (0 = void, k = printer.materials[k-1]),
// row-major, row 0 at minimum y.
struct Slice {
  int layer = 0;  // 0-based global layer index
  std::span<const std::uint8_t> slots;
};

// Figures the engine reports when the print is complete.
struct RenderStats {
  std::int64_t voxelsProcessed = 0;   // voxels of all slabs, empty or not
  double wallSeconds = 0;
  double firstSliceSeconds = 0;
  std::size_t peakEngineBytes = 0;    // engine's own accounting
  std::size_t peakResidentBytes = 0;  // process VmHWM
  int threads = 0;
  // Voxel rows that crossed a surface an odd number of times: each is a
  // hole in a mesh (or a crack in a displaced surface) and stays empty.
  std::int64_t openRows = 0;
  // Micro vertices whose displacement was longer than their object's
  // displacement bound and was shortened to it (the user's bound was too
  // small for the fablet).
  std::int64_t clampedDisplacements = 0;
  // Dither quality report (per material target vs achieved fraction and
  // local error over 8x8 and 8x8x8 windows); null when not computed.
  nlohmann::json ditherQuality;
};

class SliceSink {
 public:
  virtual ~SliceSink() = default;
  // Called once before any slice. Throws InputError if the print cannot be
  // written (unwritable folder, sizes beyond the format's limits).
  virtual void begin(const PrintInfo& info) = 0;
  // Layers to skip because a previous run already wrote them (--resume);
  // default: none. Called after begin().
  virtual int resumeFromLayer() { return -1; }
  // A slab's worth of consecutive layers, in increasing layer order.
  virtual void consume(std::span<const Slice> slices) = 0;
  // The print is complete: write manifests and finalize.
  virtual void finish(const RenderStats& stats) = 0;
};

}  // namespace openfab::output
