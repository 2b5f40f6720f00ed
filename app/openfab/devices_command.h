#pragma once
// `openfab devices`: the Vulkan devices the runtime can use.
#include <CLI/CLI.hpp>

namespace openfab::cli {

void addDevicesCommand(CLI::App& app);

}  // namespace openfab::cli
