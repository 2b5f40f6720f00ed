#include "app/openfab/export_command.h"

#include <cstdio>

#include "app/openfab/cli_support.h"
#include "core/fablet/fablet_runtime.h"
#include "core/common/error.h"
#include "core/export/export_world.h"
#include "core/world/world_file.h"

namespace openfab::cli {
namespace {

struct ExportArgs {
  std::string world;
  std::string printer;
  std::string output = "export";
  std::string dither;
  std::string device;
  int threads = 0;
  double budgetMb = 1024;
  bool resume = false;
  bool quiet = false;
  bool listPrinters = false;
};

void listPrinters() {
  for (const auto& name : exporter::availableProfiles()) {
    const auto profile = exporter::loadPrinterProfile(name);
    std::printf("%-22s %s\n", name.c_str(), profile.description.c_str());
  }
  std::printf("\nsearch path (first match wins):\n");
  for (const auto& dir : exporter::profileSearchPath()) std::printf("  %s\n", dir.string().c_str());
}

void runExport(const ExportArgs& args) {
  if (args.listPrinters) return listPrinters();
  if (args.world.empty()) throw InputError("export", "a fab world (WORLD.fab) is required");
  if (args.printer.empty()) throw InputError("--printer", "a printer profile name or .json file is required");
  if (!(args.budgetMb > 0) || args.budgetMb > 1 << 24)
    throw InputError("--memory-budget", "expected a size in MB between 1 and 16777216");
  if (args.threads < 0) throw InputError("--threads", "must be 0 (all cores) or more");

  const exporter::PrinterProfile profile = exporter::loadPrinterProfile(args.printer);
  const auto runtime = fabletRuntimeFor(args.world, args.device);
  const world::FabWorld world = world::loadFabWorld(args.world);
  if (!args.quiet) warnAboutShapes(world);

  engine::RenderOptions render;
  render.memoryBudgetBytes = static_cast<std::size_t>(args.budgetMb * 1024 * 1024);
  render.dither = args.dither;
  render.threads = args.threads;
  render.stages = runtime->stageFactory();
  render.cancel = &interruptToken();
  render.jobName = std::filesystem::path(args.world).stem().string();

  exporter::PrinterExportOptions output;
  output.outputDir = args.output;
  output.resume = args.resume;
  const output::RenderStats stats = exporter::exportWorld(world, profile, output, render);
  if (!args.quiet)
    std::fprintf(stderr, "exported %svoxels for %s in %s; peak memory %s\n",
                 humanCount(double(stats.voxelsProcessed)).c_str(), profile.printer.name.c_str(),
                 humanSeconds(stats.wallSeconds).c_str(), humanBytes(double(stats.peakResidentBytes)).c_str());
  const auto manifest = std::filesystem::absolute(args.output) / "export-manifest.json";
  std::printf("manifest: %s\n", manifest.lexically_normal().string().c_str());
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand(
      "export",
      "Render a fab world for a printer profile (--printer) into the formats that printer takes: voxel-print PNG "
      "stacks and material masks, mask-projection packages (SL1-style zip), per-material STL and 3MF, support "
      "map, and export-manifest.json");
  sub->add_option("world", args->world, "The fab world (.fab)");
  sub->add_option("-p,--printer", args->printer,
                  "Printer profile: a name from --list-printers or a path to a profile .json");
  sub->add_option("-o,--output", args->output, "Output folder")->capture_default_str();
  sub->add_option("--threads", args->threads, "Worker threads (0: all cores)")->capture_default_str();
  sub->add_option("--memory-budget", args->budgetMb, "Memory budget for slab data, in MB")->capture_default_str();
  sub->add_option("--dither", args->dither, "Dither method (default: the world's render.dither)");
  sub->add_option("--device", args->device, "Compute device for fablets: an index or part of a name (see `openfab devices`)");
  sub->add_flag("--resume", args->resume, "Continue an interrupted export in the same output folder");
  sub->add_flag("--list-printers", args->listPrinters, "List the printer profiles found and the search path");
  sub->add_flag("-q,--quiet", args->quiet, "No summary on stderr");
  sub->callback([args] { runExport(*args); });
}

}  // namespace openfab::cli
