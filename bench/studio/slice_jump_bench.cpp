// Studio slice-jump benchmark (issue 7): how long the preview takes to show
// a layer it has not prefetched, when the user drags the slider far. A
// preview session places each world state once (ui/preview/preview_session.h)
// and each slice then renders only its layer, the stages keeping their
// caches; before, every slice placed the print again. Both are measured
// here, on the same layers of each sample world, so the report carries its
// own before and after. Writes one JSON object.
#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/studio/report.h"
#include "core/world/world_file.h"
#include "ui/preview/fablet_runtime.h"
#include "ui/preview/preview_session.h"

using namespace openfab;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  // Optional: the JSON path, then the one sample to run (for profiling).
  const std::string out = argc > 1 ? argv[1] : "";
  const std::string only = argc > 2 ? argv[2] : "";
  const ui::FabletRuntime runtime = ui::openflFabletRuntime("");
  const engine::StageFactory stages = runtime({});
  const char* samples[] = {"spiky-armadillo", "insect-in-amber", "magic-postcard", "marble-table"};
  nlohmann::json worlds = nlohmann::json::array();
  for (const char* name : samples) {
    if (!only.empty() && only != name) continue;
    const std::string path = std::string(OPENFAB_SOURCE_DIR) + "/samples/" + name + ".fab";
    const world::FabWorld world = world::loadFabWorld(path);
    const CancelToken cancel;
    QElapsedTimer clock;
    clock.start();
    ui::PreviewSession session(world, stages, cancel);
    const double placeMs = clock.nsecsElapsed() / 1e6;
    const int n = session.layerCount();
    // Far jumps, up and down, as a drag of the slider makes them.
    const std::vector<int> layers = {n / 2, n / 5, (4 * n) / 5, n / 3, (2 * n) / 3, n / 10, (9 * n) / 10};
    session.renderSlice(layers.front(), cancel);  // first slice: kernels, caches warm up
    std::vector<double> inSession, fresh;
    for (std::size_t i = 1; i < layers.size(); ++i) {
      clock.restart();
      session.renderSlice(layers[i], cancel);
      inSession.push_back(clock.nsecsElapsed() / 1e6);
      // The same layer as each slice was made before: placed from scratch.
      clock.restart();
      ui::PreviewSession once(world, stages, cancel);
      once.renderSlice(layers[i], cancel);
      fresh.push_back(clock.nsecsElapsed() / 1e6);
    }
    worlds.push_back({{"world", std::string("samples/") + name + ".fab"},
                      {"layers", n},
                      {"placement_ms", placeMs},
                      {"jump_ms_session", {{"median", median(inSession)}, {"all", inSession}}},
                      {"jump_ms_placed_each_slice", {{"median", median(fresh)}, {"all", fresh}}}});
    std::fprintf(stderr, "%s: jump %.0f ms in a session, %.0f ms placed each slice\n", name, median(inSession),
                 median(fresh));
  }
  const nlohmann::json report = {{"benchmark", "studio_slice_jump"},
                                 {"hardware_threads", std::thread::hardware_concurrency()},
                                 {"jumps", "6 far jumps per world (layers n/5, 4n/5, n/3, 2n/3, n/10, 9n/10 after n/2)"},
                                 {"worlds", worlds}};
  bench::writeReport(report, out);
  return 0;
}
