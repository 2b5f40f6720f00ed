// Dithering throughput on a 12-inch print's slab (3600 x 3600 voxels at
// 300 DPI by default) for every ditherer, at one thread and at all threads,
// with the memory each holds (tile dithering on the graded slab); the blue-noise mask's generation and
// cached-load cost; FEA solve times for the paper's 4,800-element bar and a
// 100k-element part. Writes one JSON object (stdout or --json).
//
// Two slabs: "graded-2" (two materials graded across x, capacity 2, a round
// hole of void) and "plate-16" (a build plate of 16 parts from 24 palette
// materials, one or two materials per voxel, capacity 16, void between the
// parts): the second is where per-voxel work over every channel of the
// print would show.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/task_arena.h>

#include "core/common/atomic_file.h"
#include "core/common/memory.h"
#include "core/dither/blue_noise_mask.h"
#include "core/dither/error_diffusion_ditherer.h"
#include "core/dither/tile_ditherer.h"
#include "core/tiles/tile_library.h"
#include "core/fea/tensile_test.h"

using namespace openfab;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

engine::MixtureGrid gradedSlab(int nx, int ny, int nz) {
  engine::MixtureGrid grid(std::size_t(nx) * ny * nz, 2);
  const engine::MaterialSlot slots[] = {1, 2};
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double dx = x - nx / 2.0, dy = y - ny / 2.0;
        if (dx * dx + dy * dy < 0.04 * nx * nx) continue;
        const float t = float(x) / float(nx);
        const float q[] = {1 - t, t};
        grid.set((std::size_t(z) * ny + y) * nx + x, slots, q);
      }
  return grid;
}

// 4 x 4 parts, each a square covering 80 % of its cell of the plate. Part
// p uses materials 1 + (p*3) % 24 and 1 + (p*3 + 1) % 24, graded across
// the part; every fourth part is a single material.
engine::MixtureGrid plateSlab(int nx, int ny, int nz) {
  constexpr int kParts = 4, kMaterials = 24;
  engine::MixtureGrid grid(std::size_t(nx) * ny * nz, 16);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int px = x * kParts / nx, py = y * kParts / ny;
        const double u = double(x) * kParts / nx - px, w = double(y) * kParts / ny - py;
        if (u < 0.1 || u > 0.9 || w < 0.1 || w > 0.9) continue;
        const int part = py * kParts + px;
        const std::size_t v = (std::size_t(z) * ny + y) * nx + x;
        const engine::MaterialSlot slots[] = {engine::MaterialSlot(1 + (part * 3) % kMaterials),
                                              engine::MaterialSlot(1 + (part * 3 + 1) % kMaterials)};
        if (part % 4 == 3) {
          grid.setSingle(v, slots[0]);
          continue;
        }
        const float t = float((u - 0.1) / 0.8);
        const float q[] = {1 - t, t};
        grid.set(v, slots, q);
      }
  return grid;
}

nlohmann::json feaSolve(int nx, int ny, int nz, fea::Support support) {
  fea::ElasticGrid g(nx, ny, nz, 0.5e-3);
  g.poisson = 0.45;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) g.modulus[g.element(x, y, z)] = 7.79e5 * std::pow(2.31e8 / 7.79e5, (y + 0.5) / ny);
  fea::TensileSetup setup;
  setup.axis = 1;
  setup.support = support;
  const auto t0 = std::chrono::steady_clock::now();
  const fea::TensileResult r = fea::runTensileTest(g, setup);
  return {{"elements", g.elementCount()}, {"dofs", 3 * g.nodeCount()}, {"seconds", seconds(t0)},
          {"iterations", r.solve.iterations}, {"elongation_m", r.elongation}};
}

// Dithers one warm-up slab (fetches the blue-noise mask, sizes the error
// plane), then `slabs` consecutive slabs, timed.
using MakeDitherer = std::function<std::unique_ptr<dither::Ditherer>()>;

nlohmann::json timeMethod(const std::string& name, const MakeDitherer& make, const engine::MixtureGrid& grid, int nx,
                          int ny, int nz, int slabs, std::vector<std::uint8_t>& slots) {
  auto d = make();
  const dither::SlabShape first{nx, ny, nz, 0};
  d->ditherSlab(grid, first, slots);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (int s = 1; s <= slabs; ++s) d->ditherSlab(grid, {nx, ny, nz, s * nz}, slots);
  const double t = seconds(t0), cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double voxels = double(grid.voxelCount()) * slabs;
  // CPU seconds as well as wall: on a shared machine the wall figure at
  // two threads depends on what else runs.
  nlohmann::json m = {{"method", name},
                      {"seconds", t},
                      {"cpu_seconds", cpu},
                      {"voxels_per_second", voxels / t},
                      {"voxels_per_cpu_second", voxels / cpu},
                      {"ditherer_bytes_for_slab", d->bytesFor(first)}};
  if (auto* ed = dynamic_cast<dither::ErrorDiffusionDitherer*>(d.get())) m["ditherer_bytes_held"] = ed->heldBytes();
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Dithering and FEA benchmark"};
  int nx = 3600, ny = 3600, nz = 4, slabs = 2;
  std::string json, only;
  bool skipLargeFea = false, skipFea = false;
  app.add_option("--nx", nx, "voxels along x (12 inch at 300 DPI = 3600)")->capture_default_str();
  app.add_option("--ny", ny, "voxels along y")->capture_default_str();
  app.add_option("--layers", nz, "layers per slab")->capture_default_str();
  app.add_option("--slabs", slabs, "timed slabs per method")->capture_default_str();
  app.add_option("--only", only, "run only this slab (graded-2 or plate-16)");
  app.add_flag("--skip-large-fea", skipLargeFea, "skip the 100k-element solve");
  app.add_flag("--skip-fea", skipFea, "skip both FEA solves");
  app.add_option("--json", json, "write the result here (default: stdout)");
  CLI11_PARSE(app, argc, argv);

  const int threads = tbb::this_task_arena::max_concurrency();
  nlohmann::json result = {{"benchmark", "dither"},
                           {"threads", threads},
                           {"slab", {{"nx", nx}, {"ny", ny}, {"layers", nz}, {"timed_slabs", slabs}}}};
  {
    const auto t0 = std::chrono::steady_clock::now();
    const dither::BlueNoiseMask mask = dither::BlueNoiseMask::generate(32);
    const double generate = seconds(t0);
    const auto file = std::filesystem::temp_directory_path() / "openfab-bench-blue-noise.bin";
    mask.write(file);
    const auto t1 = std::chrono::steady_clock::now();
    const bool ok = dither::BlueNoiseMask::read(file, 32).has_value();
    result["blue_noise_mask"] = {{"size", 32}, {"generate_seconds", generate}, {"cached_read_seconds", seconds(t1)},
                                 {"read_ok", ok}};
    std::filesystem::remove(file);
  }
  // The paper's 3x3 level-0 library, built here (under a second).
  dither::TileDitherSpec tileSpec;
  {
    tiles::LibraryOptions options;
    options.side = 3;
    tileSpec.patterns = tiles::buildLibrary(options).top();
    tileSpec.softModulus = options.soft, tileSpec.hardModulus = options.hard;
    tileSpec.softSlot = 1, tileSpec.hardSlot = 2;
  }
  nlohmann::json scenes = nlohmann::json::array();
  for (const char* scene : {"graded-2", "plate-16"}) {
    if (!only.empty() && only != scene) continue;
    const bool plate = std::string(scene) == "plate-16";
    const engine::MixtureGrid grid = plate ? plateSlab(nx, ny, nz) : gradedSlab(nx, ny, nz);
    std::vector<std::uint8_t> slots(grid.voxelCount());
    nlohmann::json methods = nlohmann::json::array();
    std::vector<std::pair<std::string, MakeDitherer>> ditherers;
    for (const char* name : {"threshold", "floyd-steinberg", "error-diffusion-3d", "blue-noise"})
      ditherers.push_back({name, [name] { return dither::makeDitherer(name, world::FabWorld{}); }});
    // Tiles of the graded pair (slots 1 and 2) only: the plate's parts are
    // other materials, which the tile ditherer merely thresholds.
    if (!plate) ditherers.push_back({"tiles-3x3-tensile", [&] { return std::make_unique<dither::TileDitherer>(tileSpec); }});
    for (const auto& [name, make] : ditherers) {
      nlohmann::json m = timeMethod(name, make, grid, nx, ny, nz, slabs, slots);
      const double all = m["voxels_per_second"];
      const nlohmann::json single =
          tbb::task_arena(1).execute([&] { return timeMethod(name, make, grid, nx, ny, nz, slabs, slots); });
      const double one = single["voxels_per_second"];
      m["voxels_per_second_1_thread"] = one;
      m["voxels_per_cpu_second_1_thread"] = single["voxels_per_cpu_second"];
      std::fprintf(stderr, "%-9s %-20s %7.1f Mvoxel/s (%d threads) %7.1f (1 thread)\n", scene, name.c_str(), all / 1e6,
                   threads, one / 1e6);
      methods.push_back(m);
    }
    scenes.push_back({{"slab", scene},
                      {"capacity", grid.capacity()},
                      {"mixture_grid_bytes", grid.voxelCount() * engine::MixtureGrid::bytesPerVoxel(grid.capacity())},
                      {"dither", methods}});
  }
  result["slabs"] = scenes;
  if (!skipFea) {
    result["fea_bar_4800"] = feaSolve(12, 100, 4, fea::Support::Clamped);
    if (!skipLargeFea) result["fea_part_100k"] = feaSolve(40, 50, 50, fea::Support::Clamped);
  }
  result["peak_resident_bytes"] = peakResidentBytes();
  if (json.empty())
    std::printf("%s\n", result.dump(2).c_str());
  else
    writeFileAtomically(json, result.dump(2) + "\n");
  return 0;
}
