// Render benchmark: the armadillo scaled to a height at 300 DPI, voxelized
// and written as a PNG stack (or discarded, to measure classification
// alone), in one material or through a fablet (--fablet, with --uniforms;
// the fablet's materials are "a" and "b"); or a whole sample fab world
// (--world) scaled so the print's longest side is --height-in inches, at
// 300 DPI. Writes one JSON object; run once per size, since peak RSS is
// per process (bench/render/run.sh and run_fablets.sh run the sizes).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "bench/armadillo_world.h"
#include "core/common/atomic_file.h"
#include "core/common/memory.h"
#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/output/png_stack_sink.h"
#include "core/world/world_file.h"

namespace {

class DiscardSink final : public openfab::output::SliceSink {
 public:
  void begin(const openfab::output::PrintInfo&) override {}
  void consume(std::span<const openfab::output::Slice> slices) override {
    for (const auto& s : slices)
      for (auto v : s.slots) occupied += v != 0;
  }
  void finish(const openfab::output::RenderStats&) override {}
  std::int64_t occupied = 0;
};

// Scales every object of `w` about the print's centre (on the plate) so the
// print's longest side is `sizeMm`, at 300 DPI, with room to spare.
void scaleWorld(openfab::world::FabWorld& w, double sizeMm) {
  using namespace openfab;
  geometry::Box3 box;
  for (const auto& o : w.objects)
    for (const auto& p : w.placedPositions(o)) box.extend(p);
  const glm::dvec3 size = box.size();
  const double s = sizeMm / std::max({size.x, size.y, size.z});
  const glm::dvec3 centre((box.lo.x + box.hi.x) / 2, (box.lo.y + box.hi.y) / 2, box.lo.z);
  const double room = sizeMm * 1.5 + 20;
  const glm::dvec3 to(room / 2, room / 2, box.lo.z * s);
  const glm::dmat4 move = glm::translate(glm::dmat4(1.0), to) * glm::scale(glm::dmat4(1.0), glm::dvec3(s)) *
                          glm::translate(glm::dmat4(1.0), -centre);
  for (auto& o : w.objects) o.transform = move * o.transform;
  w.printer.dpiX = w.printer.dpiY = 300;
  w.printer.layerThicknessMm = 25.4 / 300;
  w.printer.buildVolumeMm = {room, room, room};
}

// A new folder for the slices, so that benchmarks run side by side do not
// write into (and remove) each other's.
std::filesystem::path freshSliceFolder() {
  std::string pattern = (std::filesystem::temp_directory_path() / "openfab-bench-slices-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a slice folder in " + pattern);
  return pattern;
}

// Removes the slice folder however the run ends.
struct RemovedAfter {
  std::filesystem::path folder;
  ~RemovedAfter() {
    std::error_code ignored;
    if (!folder.empty()) std::filesystem::remove_all(folder, ignored);
  }
};

int run(int argc, char** argv) {
  CLI::App app{"OpenFab render benchmark"};
  double heightIn = 3;
  std::string mesh = std::string(OPENFAB_SOURCE_DIR) + "/samples/meshes/armadillo-closed-29k.obj";
  std::string out;
  std::string json;
  bool discard = false;
  int threads = 0;
  std::string fablet, uniforms = "{}", dither;
  app.add_option("--height-in", heightIn, "Print height in inches");
  app.add_option("--mesh", mesh, "Mesh file");
  app.add_option("--out", out, "Slice folder, removed afterwards (default: a new one in the temporary folder)");
  app.add_option("--json", json, "Write the result here (default: stdout)");
  app.add_option("--threads", threads, "Threads (0: all)");
  app.add_flag("--discard", discard, "Count voxels instead of writing PNGs (classification alone)");
  app.add_option("--fablet", fablet, "Fablet (.ofl) for the armadillo instead of one material");
  app.add_option("--uniforms", uniforms, "The fablet's uniform values as JSON");
  app.add_option("--dither", dither, "Dither method (default: threshold)");
  std::string worldFile;
  double liftMm = 0;
  app.add_option("--lift-mm", liftMm, "Raise the armadillo off the plate (room for a displacement below it)");
  app.add_option("--world", worldFile, "A fab world to render instead of the armadillo, scaled to --height-in along its longest side");
  std::string fabletCache;
  app.add_option("--fablet-cache", fabletCache,
                 "Compile fablets through this content-addressed cache folder, as `openfab render` does with "
                 "~/.cache/openfab/fablets (default: in memory, so compiling counts)");
  std::pair<int, int> slices1{0, 0};
  app.add_option("--slices", slices1, "Render only slices A..B (1-based, inclusive), to profile one height of a large print")
      ->delimiter(':');
  CLI11_PARSE(app, argc, argv);
  // Compiled in memory is a fablet's first render, so the driver's own
  // shader cache must not hold its kernels from an earlier run either
  // (Mesa keeps lavapipe's compiled kernels in ~/.cache/mesa_shader_cache:
  // with it, runs after the first left out the driver's compile).
  if (fabletCache.empty()) setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);

  using namespace openfab;
  // Times count from here, before the world is read, as `openfab render`'s do.
  const auto started = std::chrono::steady_clock::now();
  // By default the fablet is compiled in memory, so compile time is part
  // of the measured start-up (and of the time to the first slice); with a
  // cache that holds it, a run starts as a repeated `openfab render` does,
  // and as there the device opens and the fablets compile while the world
  // loads.
  fablet::RuntimeOptions runtime;
  runtime.cacheRoot = fabletCache;
  const auto fablets = std::make_shared<fablet::FabletRuntime>(runtime);
  std::vector<std::filesystem::path> ahead;
  if (!worldFile.empty())
    ahead = world::fabletFiles(worldFile);
  else if (!fablet.empty())
    ahead.push_back(fablet);
  if (!ahead.empty()) fablets->startAhead(ahead);
  world::FabWorld w;
  if (!worldFile.empty()) {
    w = world::loadFabWorld(worldFile);
    scaleWorld(w, heightIn * 25.4);
    mesh = worldFile;
  } else {
    std::optional<world::FabletBinding> binding;
    if (!fablet.empty()) binding = world::FabletBinding{fablet, nlohmann::json::parse(uniforms), std::nullopt};
    w = bench::armadilloWorld(mesh, heightIn * 25.4, 400, liftMm, binding);
  }
  w.validate();

  engine::RenderOptions options;
  options.startedAt = started;
  options.threads = threads;
  options.jobName = "armadillo";
  options.dither = dither;  // empty: the world's own
  options.stages = fablets->stageFactory();
  if (slices1.first > 0) options.layers = std::pair{slices1.first - 1, slices1.second - 1};
  int slices = 0;
  options.progress = [&](const engine::Progress& p) { slices = p.layersTotal; };
  MemoryLedger ledger;
  output::RenderStats stats;
  std::int64_t occupied = -1;
  if (discard) {
    DiscardSink sink;
    stats = engine::render(w, options, sink, &ledger);
    occupied = sink.occupied;
  } else {
    const RemovedAfter slicesGo{out.empty() ? freshSliceFolder() : std::filesystem::path(out)};
    output::PngStackOptions png;
    png.directory = slicesGo.folder;
    output::PngStackSink sink(png);
    stats = engine::render(w, options, sink, &ledger);
  }
  // CPU seconds of the whole process: throughput per core that does not
  // depend on what else the machine is running.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpuSeconds = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec +
                            usage.ru_stime.tv_usec * 1e-6;
  const std::string name = !worldFile.empty() ? "world_" + std::filesystem::path(worldFile).stem().string()
                           : fablet.empty()   ? (discard ? "voxelize_classify" : "voxelize_png")
                                              : "fablet_" + std::filesystem::path(fablet).stem().string() +
                                                  (discard ? "_discard" : "_png");
  nlohmann::json result = {{"benchmark", name},
                           {"mesh", std::filesystem::path(mesh).filename().string()},
                           {"height_in", heightIn},
                           {"dpi", 300},
                           {"threads", stats.threads},
                           {"voxels", stats.voxelsProcessed},
                           {"wall_seconds", stats.wallSeconds},
                           {"voxels_per_second", stats.voxelsProcessed / stats.wallSeconds},
                           {"voxels_per_second_per_thread", stats.voxelsProcessed / stats.wallSeconds / stats.threads},
                           {"cpu_seconds", cpuSeconds},
                           {"voxels_per_cpu_second", stats.voxelsProcessed / cpuSeconds},
                           {"first_slice_seconds", stats.firstSliceSeconds},
                           {"slices", slices},
                           {"mean_seconds_per_slice", slices ? stats.wallSeconds / slices : 0.0},
                           {"peak_engine_bytes", stats.peakEngineBytes},
                           {"peak_rss_bytes", peakResidentBytes()}};
  if (occupied >= 0) result["occupied_voxels"] = occupied;
  if (!fablet.empty()) result["uniforms"] = nlohmann::json::parse(uniforms);
  if (!dither.empty()) result["dither"] = dither;
  result["fablets"] = fabletCache.empty() ? "compiled" : "cached";
  if (json.empty()) std::printf("%s\n", result.dump(2).c_str());
  else writeFileAtomically(json, result.dump(2) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "openfab_bench_render: %s\n", e.what());
    return 1;
  }
}
