// `openfab render WORLD.fab -o DIR`: streams the print into a PNG stack.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/openfab/cli_support.h"
#include "app/openfab/commands.h"
#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/output/png_stack_sink.h"
#include "core/world/input_fingerprint.h"
#include "core/world/world_file.h"

namespace openfab::cli {
namespace {

struct RenderArgs {
  std::string world;
  std::string output = "out";
  std::string slices;
  std::string dither;
  std::string device;
  int threads = 0;
  double budgetMb = 1024;
  bool quiet = false;
  bool resume = false;
  bool noSupport = false;
};

// "A:B" (1-based, inclusive, either end optional) -> 0-based layers.
std::optional<std::pair<int, int>> parseSlices(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const auto colon = text.find(':');
  auto number = [&](const std::string& s, int fallback) {
    if (s.empty()) return fallback;
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || v < 1) throw InputError("--slices", "expected A:B with slice numbers from 1, got '" + text + "'");
    return v - 1;
  };
  if (colon == std::string::npos) {
    const int one = number(text, 0);
    return std::make_pair(one, one);
  }
  return std::make_pair(number(text.substr(0, colon), 0), number(text.substr(colon + 1), 1 << 30));
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Progress on stderr: a self-overwriting line on a terminal, a line per
// ~10 % otherwise (logs).
class ProgressPrinter {
 public:
  ProgressPrinter() : tty_(::isatty(2)) {}
  void operator()(const engine::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = p.layersDone == p.layersTotal;
    const int decile = p.layersTotal ? p.layersDone * 10 / p.layersTotal : 10;
    if (tty_ ? (!last && now - lastPrint_ < std::chrono::milliseconds(200)) : (decile == lastDecile_ && !last)) return;
    lastPrint_ = now;
    lastDecile_ = decile;
    const double rate = p.seconds > 0 ? p.voxelsDone / p.seconds : 0;
    const double eta = p.layersDone ? p.seconds * (p.layersTotal - p.layersDone) / p.layersDone : 0;
    std::fprintf(stderr, "%s[%d/%d slices] %svoxels/s, ETA %s%s", tty_ ? "\r" : "", p.layersDone, p.layersTotal,
                 humanCount(rate).c_str(), humanSeconds(eta).c_str(), tty_ ? "   " : "\n");
    if (tty_ && last) std::fputc('\n', stderr);
  }

 private:
  bool tty_;
  std::chrono::steady_clock::time_point lastPrint_{};
  int lastDecile_ = -1;
};

void runRender(const RenderArgs& args) {
  if (!(args.budgetMb > 0) || args.budgetMb > 1 << 24)
    throw InputError("--memory-budget", "expected a size in MB between 1 and 16777216");
  if (args.threads < 0) throw InputError("--threads", "must be 0 (all cores) or more");
  const auto started = std::chrono::steady_clock::now();
  const auto runtime = fabletRuntimeFor(args.world, args.device);
  const world::FabWorld world = world::loadFabWorld(args.world);
  if (!args.quiet) warnAboutShapes(world);

  engine::RenderOptions options;
  options.startedAt = started;
  options.memoryBudgetBytes = static_cast<std::size_t>(args.budgetMb * 1024 * 1024);
  options.layers = parseSlices(args.slices);
  options.dither = args.dither;
  if (args.noSupport) options.support = false;
  options.threads = args.threads;
  options.stages = runtime->stageFactory();
  options.cancel = &interruptToken();
  options.jobName = std::filesystem::path(args.world).stem().string();
  ProgressPrinter printer;
  if (!args.quiet) options.progress = std::ref(printer);

  output::PngStackOptions png;
  png.directory = args.output;
  png.resume = args.resume;
  const std::string text = fileText(args.world);
  // The key covers everything that changes the slices' bytes.
  const std::string keyText = text + "\n" + world::inputFingerprint(world) + args.dither + "\n" + args.slices + (args.noSupport ? "\nno-support" : "");
  png.renderKey = crc32Hex(crc32Of({reinterpret_cast<const std::uint8_t*>(keyText.data()), keyText.size()}));
  output::PngStackSink sink(png);

  const output::RenderStats stats = engine::render(world, options, sink);
  const int firstRequested = options.layers ? options.layers->first : 0;
  if (sink.resumeFromLayer() > firstRequested)
    std::fprintf(stderr, "resumed after slice %d (earlier slices were complete and verified)\n", sink.resumeFromLayer());
  if (!args.quiet) {
    std::fprintf(stderr,
                 "rendered %svoxels in %s (%svoxels/s) on %d threads; first slice after %s; "
                 "peak memory %s (engine %s)\n",
                 humanCount(double(stats.voxelsProcessed)).c_str(), humanSeconds(stats.wallSeconds).c_str(),
                 humanCount(stats.wallSeconds > 0 ? stats.voxelsProcessed / stats.wallSeconds : 0).c_str(),
                 stats.threads, humanSeconds(stats.firstSliceSeconds).c_str(),
                 humanBytes(double(stats.peakResidentBytes)).c_str(), humanBytes(double(stats.peakEngineBytes)).c_str());
  }
  if (stats.openRows > 0)
    std::fprintf(stderr, "warning: %lld voxel rows crossed a surface an odd number of times (an open mesh) and stayed empty\n",
                 static_cast<long long>(stats.openRows));
  if (stats.clampedDisplacements > 0)
    std::fprintf(stderr,
                 "warning: %lld displaced points went further than their object's displacement_bound and were held to "
                 "it; raise the bound to print the fablet's full displacement\n",
                 static_cast<long long>(stats.clampedDisplacements));
  std::printf("slices: %s\n", std::filesystem::absolute(args.output).lexically_normal().string().c_str());
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* sub = app.add_subcommand("render", "Render a fab world into a PNG slice stack with a manifest");
  sub->add_option("world", args->world, "The fab world (.fab)")->required();
  sub->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  sub->add_option("--slices", args->slices, "Slices to render, A:B (1-based, inclusive; A: or :B open-ended)");
  sub->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  sub->add_option("--memory-budget", args->budgetMb, "Memory budget for slab data, in MB")->capture_default_str();
  sub->add_option("--dither", args->dither, "Dither method (default: the world's render.dither)");
  sub->add_option("--device", args->device, "Compute device for fablets: an index or part of a name (see `openfab devices`)");
  sub->add_flag("--no-support", args->noSupport, "No support material, whatever the world says");
  sub->add_flag("--resume", args->resume, "Continue after the last complete slice of an interrupted render");
  sub->add_flag("-q,--quiet", args->quiet, "No progress or summary on stderr");
  sub->callback([args] { runRender(*args); });
}

}  // namespace openfab::cli
