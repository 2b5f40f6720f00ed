#pragma once
// `openfab export WORLD.fab --printer NAME -o OUT`: renders a fab world on a
// printer profile's machine into every format the profile names.
#include <CLI/CLI.hpp>

namespace openfab::cli {

void addExportCommand(CLI::App& app);

}  // namespace openfab::cli
