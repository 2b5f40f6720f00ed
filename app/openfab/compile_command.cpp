#include "app/openfab/compile_command.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/common/error.h"
#include "core/openfl/fablet_cache.h"

namespace openfab::cli {
namespace {

struct CompileArguments {
  std::string fablet;
  std::string cacheDir;
  std::string emit;
  std::uint32_t loopLimit = openfl::abi::kDefaultLoopLimit;
};

std::string readSource(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read the fablet file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void runCompile(const CompileArguments& args) {
  openfl::CompileOptions options;
  options.loopLimit = args.loopLimit;
  std::string source = readSource(args.fablet);
  if (args.emit == "glsl") {
    // Still compiled to SPIR-V, so the GLSL shown is GLSL that works.
    openfl::CompiledFablet fablet = openfl::compileFablet(source, args.fablet, options);
    for (const auto* module : {&fablet.surface, &fablet.volume, &fablet.intervalSurface})
      if (*module) std::fputs((*module)->glsl.c_str(), stdout);
    return;
  }
  std::filesystem::path root = args.cacheDir.empty() ? openfl::defaultCacheRoot() : std::filesystem::path(args.cacheDir);
  openfl::CompiledFablet fablet = openfl::compileFablet(source, args.fablet, options);
  std::filesystem::path entry = openfl::storeInCache(fablet, root);
  std::printf("%s: fablet %s compiled to %s\n", args.fablet.c_str(), fablet.name.c_str(), entry.string().c_str());
}

}  // namespace

void addCompileCommand(CLI::App& app) {
  auto args = std::make_shared<CompileArguments>();
  CLI::App* sub = app.add_subcommand(
      "compile",
      "Compile an OpenFL fablet to SPIR-V kernels (surface, volume, interval surface) and a reflection JSON, "
      "stored in a cache folder named by the content hash");
  sub->add_option("fablet", args->fablet, "The fablet source (.ofl)")->required();
  sub->add_option("-o,--cache-dir", args->cacheDir, "Cache folder (default: $XDG_CACHE_HOME/openfab/fablets)");
  sub->add_option("--emit", args->emit, "Print the generated code instead of caching it")->check(CLI::IsMember({"glsl"}));
  sub->add_option("--loop-limit", args->loopLimit,
                  "Default loop iterations per kernel invocation before the fablet is stopped and reported")
      ->check(CLI::Range(1u, 0xFFFFFFFFu));
  sub->callback([args] { runCompile(*args); });
}

}  // namespace openfab::cli
