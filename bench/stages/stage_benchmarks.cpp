// Micro-benchmarks of the pipeline's stages (Google Benchmark), each on a
// real input: the armadillo at 300 DPI for voxelization and nearest-surface
// queries, the Marble fablet's volume phase on the compute device, one
// Floyd-Steinberg layer of a two-material gradient, and one slice's PNG.
// bench/run-suite.sh writes their JSON to bench/results/stages.json.
#include <benchmark/benchmark.h>

#include <array>
#include <functional>
#include <numeric>
#include <random>

#include "bench/armadillo_world.h"
#include "core/dither/ditherer.h"
#include "core/engine/placed_object.h"
#include "core/fablet/displaced_nearest.h"
#include "core/fablet/fablet_runtime.h"
#include "core/fablet/nearest_cells.h"
#include "core/fablet/nearest_surface.h"
#include "core/output/png_encode.h"
#include "core/output/slot_png.h"
#include "core/voxel/parity_voxelizer.h"

namespace {

using namespace openfab;

// The armadillo 3 inches tall at 300 DPI, in the middle of a build volume.
const world::FabWorld& armadilloWorld() {
  static const world::FabWorld w =
      bench::armadilloWorld(std::string(OPENFAB_SOURCE_DIR) + "/samples/meshes/armadillo-closed-29k.obj", 76.2, 200);
  return w;
}

// One layer through the middle of the armadillo: crossings and inside runs
// (items: the voxels of the layer window, classified by their runs).
void VoxelizeLayer(benchmark::State& state) {
  const world::FabWorld& w = armadilloWorld();
  const auto placed = engine::placeObjects(w, engine::frameOf(w.printer), engine::makeConstantStage);
  const engine::PlacedObject& o = placed[0];
  const voxel::LayerWindow window{(o.bounds.layerLo + o.bounds.layerHi) / 2, o.bounds.rowLo, o.bounds.rowHi,
                                  o.bounds.colLo, o.bounds.colHi};
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t t = 0; t < o.triangles.size(); ++t)
    if (o.triangles[t].firstLayer <= window.layer && o.triangles[t].lastLayer >= window.layer) candidates.push_back(t);
  std::vector<voxel::Crossing> crossings;
  std::vector<voxel::Run> runs;
  std::int64_t openRows = 0;
  state.counters["triangles"] = double(candidates.size());
  for (auto _ : state) {
    crossings.clear();
    runs.clear();
    voxel::collectCrossings(o.triangles, candidates, window, crossings);
    voxel::crossingsToRuns(crossings, window, runs, openRows);
    benchmark::DoNotOptimize(runs.data());
  }
  state.counters["runs"] = double(runs.size());
  state.SetItemsProcessed(state.iterations() * std::int64_t(window.rowHi - window.rowLo) * (window.colHi - window.colLo));
}
BENCHMARK(VoxelizeLayer)->Unit(benchmark::kMillisecond);

// Exact nearest-surface queries for a block of 64 rows x 8 layers through
// the armadillo's middle (one layer of cells), the cells' construction
// included, as a slab pays it.
// A block of 64 rows x 8 layers through the armadillo's middle, the voxels
// a nearest-surface structure answers for a slab.
std::vector<glm::ivec3> middleBlock(const world::FabWorld& w) {
  const auto placed = engine::placeObjects(w, engine::frameOf(w.printer), engine::makeConstantStage);
  const engine::VoxelBounds& b = placed[0].bounds;
  std::vector<glm::ivec3> voxels;
  const int midRow = (b.rowLo + b.rowHi) / 2, midLayer = ((b.layerLo + b.layerHi) / 2) & ~7;
  for (int z = midLayer; z < midLayer + 8; ++z)
    for (int row = midRow - 32; row < midRow + 32; ++row)
      for (int x = b.colLo; x < b.colHi; ++x) voxels.push_back({x, row, z});
  return voxels;
}

// Answers every voxel of `voxels` by rows, as the volume stage does, the
// structure's preparation included (items: voxels).
void queryBlock(benchmark::State& state, const std::function<std::unique_ptr<fablet::NearestIndex>()>& make,
                const std::vector<glm::ivec3>& voxels) {
  std::vector<fablet::NearestPoint> row;
  for (auto _ : state) {
    auto index = make();
    index->prepare(voxels);
    float sum = 0;
    for (std::size_t i = 0; i < voxels.size();) {
      std::size_t n = 1;
      while (i + n < voxels.size() && voxels[i + n].y == voxels[i].y && voxels[i + n].z == voxels[i].z) ++n;
      row.resize(n);
      index->queryRun(voxels[i], row);
      for (const auto& h : row) sum += h.distance;
      i += n;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(voxels.size()));
}

void NearestCellsBlock(benchmark::State& state) {
  const world::FabWorld& w = armadilloWorld();
  std::vector<glm::vec3> positions;
  for (const auto& p : w.placedPositions(w.objects[0])) positions.emplace_back(p);
  const fablet::NearestSurface surface(positions, w.shapes[0].mesh->triangles);
  const voxel::VoxelFrame frame = engine::frameOf(w.printer);
  queryBlock(state, [&] { return std::make_unique<fablet::NearestCells>(surface, frame); }, middleBlock(w));
}
BENCHMARK(NearestCellsBlock)->Unit(benchmark::kMillisecond);

// The same block on the armadillo displaced by Spikes (0.8 mm spikes 2 mm
// apart): candidate patches, their displacement on demand, the narrowing
// and the micro-triangle searches (docs/fablet-runtime.md, "Displaced
// objects").
void DisplacedNearestBlock(benchmark::State& state) {
  world::FabWorld w = armadilloWorld();
  w.objects[0].materialId.reset();
  w.objects[0].fablet = world::FabletBinding{std::string(OPENFAB_SOURCE_DIR) + "/samples/fablets/Spikes.ofl",
                                             {{"light", "a"}, {"dark", "b"}, {"core", "a"}, {"height", 0.8},
                                              {"period", 2.0}, {"stripe", 3.0}, {"depth", 0.8}},
                                             std::nullopt};
  auto stage = std::make_shared<fablet::FabletRuntime>()->makeStage(w, w.objects[0], {});
  const voxel::VoxelFrame frame = engine::frameOf(w.printer);
  // The block is placed from the undisplaced world: placing needs no fablet.
  queryBlock(state, [&] { return std::make_unique<fablet::DisplacedNearest>(*stage->surfacePhase(), frame); },
             middleBlock(armadilloWorld()));
}
BENCHMARK(DisplacedNearestBlock)->Unit(benchmark::kMillisecond)->UseRealTime();

// The Marble fablet's volume phase on 2^20 voxels of one slab.
void MarbleVolumeStage(benchmark::State& state) {
  world::FabWorld w = armadilloWorld();
  w.objects[0].materialId.reset();
  w.objects[0].fablet = world::FabletBinding{std::string(OPENFAB_SOURCE_DIR) + "/samples/fablets/Marble.ofl",
                                             {{"light", "a"}, {"dark", "b"}, {"scale", 0.35}, {"distortion", 5.0}},
                                             std::nullopt};
  auto stage = std::make_shared<fablet::FabletRuntime>()->makeStage(w, w.objects[0], {});
  engine::SlabInfo slab;
  slab.columns = 1024;
  slab.rows = 64;
  slab.layers = 16;
  slab.originColumn = 500;
  slab.originRow = 500;
  slab.firstLayer = 400;
  slab.frame = engine::frameOf(w.printer);
  std::vector<engine::VoxelSpan> spans;
  for (int z = 0; z < slab.layers; ++z)
    for (int y = 0; y < slab.rows; ++y) spans.push_back({z, y, 0, slab.columns});
  engine::MixtureGrid mixtures(slab.voxelCount(), stage->maxMaterials());
  for (auto _ : state) stage->evaluate({slab, spans}, mixtures);
  state.SetItemsProcessed(state.iterations() * std::int64_t(slab.voxelCount()));
}
BENCHMARK(MarbleVolumeStage)->Unit(benchmark::kMillisecond)->UseRealTime();

// Floyd-Steinberg over one 1800 x 1800 layer of a two-material gradient.
// Real time: the next rows' inputs are gathered on another core.
void FloydSteinbergLayer(benchmark::State& state) {
  const int n = 1800;
  engine::MixtureGrid mixtures(std::size_t(n) * n, 2);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float t = float(x) / n;
      const engine::MaterialSlot slots[2] = {1, 2};
      const float amounts[2] = {1 - t, t};
      mixtures.set(std::size_t(y) * n + x, slots, amounts);
    }
  auto ditherer = dither::makeDitherer("floyd-steinberg", world::FabWorld{});
  std::vector<std::uint8_t> out(std::size_t(n) * n);
  for (auto _ : state) ditherer->ditherSlab(mixtures, {n, n, 1, 0}, out);
  state.SetItemsProcessed(state.iterations() * std::int64_t(n) * n);
}
BENCHMARK(FloydSteinbergLayer)->Unit(benchmark::kMillisecond)->UseRealTime();

// One 3600 x 3600 slice (12 inches at 300 DPI): a disc of one material
// (range 0), or of two materials dithered at random half and half (1).
std::vector<std::uint8_t> discSlots(int n, bool dithered) {
  std::vector<std::uint8_t> slots(std::size_t(n) * n, 0);
  std::mt19937 rng(3);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int dx = x - n / 2, dy = y - n / 2;
      if (dx * dx + dy * dy < n * n / 5) slots[std::size_t(y) * n + x] = dithered ? 1 + (rng() & 1) : 1;
    }
  return slots;
}
const std::vector<std::array<std::uint8_t, 3>> kDiscPalette = {{0, 0, 0}, {240, 240, 240}, {200, 30, 30}};

// The slice writer: runs of slots straight to deflate.
void EncodeSlicePng(benchmark::State& state) {
  const int n = 3600;
  const auto slots = discSlots(n, state.range(0) != 0);
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::vector<std::int64_t> counts(kDiscPalette.size(), 0);
    const auto png = output::encodeSlotPng({n, n, slots}, kDiscPalette, counts);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = double(bytes);
  state.SetItemsProcessed(state.iterations() * std::int64_t(n) * n);
}
BENCHMARK(EncodeSlicePng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The same slices through libpng and zlib (Z_RLE, level 1), the writer of
// masks and height maps and, before the run encoder, of slices.
void EncodeSlicePngWithLibpng(benchmark::State& state) {
  const int n = 3600;
  const auto slots = discSlots(n, state.range(0) != 0);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto png = output::encodePng({n, n, 3, 8, 1}, [&](int row, std::uint8_t* out) {
      for (int x = 0; x < n; ++x)
        for (int c = 0; c < 3; ++c) out[3 * x + c] = kDiscPalette[slots[std::size_t(row) * n + x]][c];
    });
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = double(bytes);
  state.SetItemsProcessed(state.iterations() * std::int64_t(n) * n);
}
BENCHMARK(EncodeSlicePngWithLibpng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
