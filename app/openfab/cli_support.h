#pragma once
// Shared pieces of the `openfab` subcommands: Ctrl-C handling, warnings
// about the world, number formatting.
#include <filesystem>
#include <memory>
#include <string>

#include "core/common/cancel.h"
#include "core/fablet/fablet_runtime.h"
#include "core/world/fab_world.h"

namespace openfab::cli {

// The token Ctrl-C (SIGINT) and SIGTERM cancel; installed on first use.
const CancelToken& interruptToken();

// Prints a warning for every open or non-manifold shape, with the rule used.
void warnAboutShapes(const world::FabWorld& world);

// The fablet runtime render and export share: the device the user chose
// and the on-disk fablet cache (compiled once, then loaded). When the world
// file binds fablets, the device starts opening and the fablets compiling
// now, while the caller loads the world.
std::shared_ptr<fablet::FabletRuntime> fabletRuntimeFor(const std::filesystem::path& world, const std::string& device);

std::string humanBytes(double bytes);
// "4800 ", "2.7 M", "1.25 G": a count with its SI prefix, to be followed
// by the unit ("%svoxels/s").
std::string humanCount(double count);
std::string humanSeconds(double seconds);

}  // namespace openfab::cli
