// Dithering throughput on a 12-inch print's slab (3600 x 3600 voxels at
// 300 DPI by default) for every ditherer, with the memory each holds; the
// blue-noise mask's generation and cached-load cost; FEA solve times for
// the paper's 4,800-element bar and a 100k-element part. Writes one JSON
// object (stdout or --json).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/memory.h"
#include "core/dither/blue_noise_mask.h"
#include "core/dither/error_diffusion_ditherer.h"
#include "core/fea/tensile_test.h"

using namespace openfab;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Two materials graded across x, with a round hole of void in the middle.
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Dithering and FEA benchmark"};
  int nx = 3600, ny = 3600, nz = 2, slabs = 2;
  std::string json;
  bool skipLargeFea = false;
  app.add_option("--nx", nx, "voxels along x (12 inch at 300 DPI = 3600)")->capture_default_str();
  app.add_option("--ny", ny, "voxels along y")->capture_default_str();
  app.add_option("--layers", nz, "layers per slab")->capture_default_str();
  app.add_option("--slabs", slabs, "slabs dithered per method")->capture_default_str();
  app.add_flag("--skip-large-fea", skipLargeFea, "skip the 100k-element solve");
  app.add_option("--json", json, "write the result here (default: stdout)");
  CLI11_PARSE(app, argc, argv);

  nlohmann::json result = {{"benchmark", "dither"}, {"slab", {{"nx", nx}, {"ny", ny}, {"layers", nz}}}};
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
  const engine::MixtureGrid grid = gradedSlab(nx, ny, nz);
  result["mixture_grid_bytes"] = grid.voxelCount() * engine::MixtureGrid::bytesPerVoxel(2);
  std::vector<std::uint8_t> slots(grid.voxelCount());
  nlohmann::json methods = nlohmann::json::array();
  for (const char* name : {"threshold", "floyd-steinberg", "error-diffusion-3d", "blue-noise"}) {
    auto d = dither::makeDitherer(name);
    const dither::SlabShape first{nx, ny, nz, 0};
    d->ditherSlab(grid, first, slots);  // warm-up (and the blue-noise mask)
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 1; s <= slabs; ++s) d->ditherSlab(grid, {nx, ny, nz, s * nz}, slots);
    const double t = seconds(t0);
    const double voxels = double(grid.voxelCount()) * slabs;
    nlohmann::json m = {{"method", name}, {"seconds", t}, {"voxels_per_second", voxels / t},
                        {"ditherer_bytes_for_slab", d->bytesFor(first)}};
    if (auto* ed = dynamic_cast<dither::ErrorDiffusionDitherer*>(d.get())) m["ditherer_bytes_held"] = ed->heldBytes();
    methods.push_back(m);
    std::fprintf(stderr, "%-20s %.1f Mvoxel/s\n", name, voxels / t / 1e6);
  }
  result["dither"] = methods;
  result["fea_bar_4800"] = feaSolve(12, 100, 4, fea::Support::Clamped);
  if (!skipLargeFea) result["fea_part_100k"] = feaSolve(40, 50, 50, fea::Support::Clamped);
  result["peak_resident_bytes"] = peakResidentBytes();
  if (json.empty())
    std::printf("%s\n", result.dump(2).c_str());
  else
    writeFileAtomically(json, result.dump(2) + "\n");
  return 0;
}
