// `openfab paths`: where this program reads the files it ships besides its
// binary, so that a user (or a test) can tell an installed copy from a
// build-tree one, and see which shader library a render would compile with.
#include <cstdio>
#include <filesystem>

#include "app/openfab/commands.h"
#include "core/common/install_layout.h"
#include "core/export/printer_profile.h"
#include "core/image/image_plugin.h"
#include "core/openfl/spirv_compiler.h"

namespace openfab::cli {
namespace {

const char* presence(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) ? "" : "  (missing)";
}

void runPaths() {
  if (const auto& prefix = install::installedPrefix())
    std::printf("install   %s (installed)\n", prefix->string().c_str());
  else
    std::printf("install   build tree, reading the sources in %s\n", install::dataDir().string().c_str());
  const std::filesystem::path shaders = openfl::defaultShaderDir();
  std::printf("shaders   %s%s\n", shaders.string().c_str(), presence(shaders));
  const std::filesystem::path samples = install::dataDir() / "samples";
  std::printf("samples   %s%s\n", samples.string().c_str(), presence(samples));
  for (const auto& dir : exporter::profileSearchPath())
    std::printf("printers  %s%s\n", dir.string().c_str(), presence(dir));
  for (const auto& path : image::pluginCandidates())
    std::printf("images    %s%s\n", path.string().c_str(), presence(path));
}

}  // namespace

void addPathsCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "paths", "Print where this openfab finds its OpenFL shader library, samples, printer profiles and image plugin "
               "(beside an installed binary, or in the source tree for a build-tree one)");
  sub->callback(runPaths);
}

}  // namespace openfab::cli
