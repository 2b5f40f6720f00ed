// Studio edit-to-slice benchmark (issue 7): how long after the user stops
// typing a fablet edit the visible slice is updated, for a 6-inch object at
// 300 DPI. One iteration is what the Studio does when the recompile timer
// fires: compile the edited fablet (OpenflCompiler, on a worker like the
// editor), then hand the new world state to SlicePreview and wait for the
// visible slice. The 300 ms typing pause before the timer fires is reported
// separately. Writes one JSON object.
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/studio/report.h"
#include "core/world/world_file.h"
#include "ui/editor/fablet_compiler.h"
#include "ui/editor/fablet_editor.h"
#include "ui/preview/fablet_runtime.h"
#include "ui/preview/slice_preview.h"

using namespace openfab;

namespace {

constexpr double kHeightMm = 152.4;  // 6 inches
constexpr int kIterations = 12;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The bunny fitted to 6 inches on a 300 DPI printer, in Marble.
world::FabWorld sixInchWorld() {
  const std::string text = R"({
    "openfab": 1,
    "printer": {"name": "bench 300 DPI", "resolution_dpi": [300, 300], "layer_thickness_mm": 0.0846667,
                "build_volume_mm": [200, 200, 200],
                "materials": [{"id": 1, "name": "light", "color": "#f2f2ee"},
                              {"id": 2, "name": "dark", "color": "#30343c"}]},
    "shapes": [{"name": "bunny", "file": "meshes/bunny-closed-6k.obj"}],
    "objects": [{"name": "bunny", "shape": "bunny",
                 "transform": {"fit_height_mm": 152.4, "place_at": [100, 100]},
                 "fablet": {"file": "fablets/Marble.ofl",
                            "uniforms": {"light": "light", "dark": "dark", "scale": 0.35, "distortion": 5.0}}}]})";
  return world::parseFabWorld(text, std::string(OPENFAB_SOURCE_DIR) + "/samples/bench.fab");
}

nlohmann::json summary(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  return {{"median", ms[ms.size() / 2]}, {"p90", ms[(ms.size() * 9) / 10]}, {"min", ms.front()}, {"max", ms.back()}};
}

}  // namespace

int main(int argc, char** argv) {
  // Every iteration is a new edit, whose kernels the driver compiles: its
  // shader cache (Mesa's, in ~/.cache/mesa_shader_cache) would hold them
  // from an earlier run of this benchmark, whose edits are the same.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  QCoreApplication app(argc, argv);
  const std::string out = argc > 1 ? argv[1] : "";
  const std::string fablet = readText(std::string(OPENFAB_SOURCE_DIR) + "/samples/fablets/Marble.ofl");
  world::FabWorld world = sixInchWorld();
  const int layer = int(kHeightMm / 2 / world.printer.layerThicknessMm);

  ui::OpenflCompiler compiler;
  ui::SlicePreview preview;
  preview.showLayer(layer);
  // The Studio's own runtime: each edit's build overrides the fablet file,
  // so every iteration binds and runs a newly compiled kernel.
  const ui::FabletRuntime runtime = ui::openflFabletRuntime("");
  std::vector<double> compileMs, sliceMs, totalMs;
  int width = 0, height = 0;
  for (int i = 0; i <= kIterations; ++i) {
    // The edit: a different vein amplitude in the fablet's code (not a
    // comment, which the compiler drops: the kernels must really change, so
    // the driver compiles a new pipeline as it does for a user's edit) and
    // a different object position, so neither compile nor slice is cached.
    std::string edited = fablet;
    const std::string vein = "0.5 + 0.5 * sin";
    const std::size_t at = edited.find(vein);
    if (at == std::string::npos) {
      std::fprintf(stderr, "Marble.ofl no longer has '%s' to edit\n", vein.c_str());
      return 1;
    }
    edited.replace(at, vein.size(), "0.5 + " + std::to_string(0.5 - 0.001 * i) + " * sin");
    world.objects[0].transform[3].x += 0.1;
    QElapsedTimer clock;
    clock.start();
    const ui::CompileOutcome outcome = compiler.compile("Marble.ofl", edited);
    const double compiled = clock.nsecsElapsed() / 1e6;
    if (!outcome.build) {
      std::fprintf(stderr, "Marble.ofl did not compile: %s\n",
                   outcome.diagnostics.empty() ? "?" : outcome.diagnostics.front().message.toStdString().c_str());
      return 1;
    }
    runtime.compileAhead(*outcome.build);  // as the Studio does on a good build
    QEventLoop wait;
    std::shared_ptr<const ui::SliceResult> shown;
    auto connection = QObject::connect(&preview, &ui::SlicePreview::sliceReady, &wait, [&](const auto& slice) {
      if (slice->generation == preview.generation()) {
        shown = slice;
        wait.quit();
      }
    });
    QObject::connect(&preview, &ui::SlicePreview::renderFailed, &wait, [&](const QString& m) {
      std::fprintf(stderr, "render failed: %s\n", m.toStdString().c_str());
      wait.exit(1);
    });
    preview.setWorld(std::make_shared<const world::FabWorld>(world),
                     runtime({{world.objects[0].fablet->path, outcome.build}}));
    if (wait.exec() != 0) return 1;
    QObject::disconnect(connection);
    const double total = clock.nsecsElapsed() / 1e6;
    width = shown->width, height = shown->height;
    if (i == 0) continue;  // warm-up: first Vulkan/glslang and allocator use
    compileMs.push_back(compiled);
    sliceMs.push_back(total - compiled);
    totalMs.push_back(total);
  }
  std::vector<double> withPause;
  for (double t : totalMs) withPause.push_back(t + ui::FabletEditor::kRecompileDelayMs);
  const nlohmann::json total = summary(totalMs);
  const nlohmann::json report = {
      {"benchmark", "studio_edit_to_slice"},
      {"object", "Stanford bunny fitted to 6 in (152.4 mm)"},
      {"dpi", 300},
      {"layer", layer},
      {"slice_voxels", {width, height}},
      {"iterations", kIterations},
      {"hardware_threads", std::thread::hardware_concurrency()},
      {"fablet", "samples/fablets/Marble.ofl compiled to SPIR-V by OpenflCompiler"},
      {"volume_stage", "the Marble fablet through the Studio's fablet runtime (core/fablet) on the default device"},
      {"compile_ms", summary(compileMs)},
      {"slice_ms", summary(sliceMs)},
      {"edit_to_slice_ms", total},
      {"typing_pause_ms", ui::FabletEditor::kRecompileDelayMs},
      {"including_typing_pause_ms", summary(withPause)},
      {"target_ms", 250},
      {"meets_target", total["median"].get<double>() <= 250}};
  bench::writeReport(report, out);
  return 0;
}
