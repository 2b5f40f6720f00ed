#pragma once
// `openfab tiles build ...`: an N-level tile pattern library with its
// report (pattern images, modulus table, plot); `openfab tiles evaluate
// ...`: the paper's tensile-bar test case with table and plots.
#include <CLI/CLI.hpp>

namespace openfab::cli {

void addTilesCommand(CLI::App& app);

}  // namespace openfab::cli
