#pragma once
// `openfab compile FABLET.ofl [-o CACHE_DIR] [--emit glsl] [--loop-limit N]`:
// the static stage of fablet compilation (OpenFL -> SPIR-V + reflection).
#include <CLI/CLI.hpp>

namespace openfab::cli {

void addCompileCommand(CLI::App& app);

}  // namespace openfab::cli
