#pragma once
// Every `openfab` subcommand registers itself on the top-level CLI11 app;
// its callback does the work and throws InputError on bad input.
#include <CLI/CLI.hpp>

namespace openfab::cli {

void addRenderCommand(CLI::App& app);
void addInfoCommand(CLI::App& app);
void addPathsCommand(CLI::App& app);

}  // namespace openfab::cli
