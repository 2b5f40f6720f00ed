#include "app/openfab/cli_support.h"

#include <csignal>
#include <cstdio>

#include "core/openfl/fablet_cache.h"
#include "core/world/world_file.h"

namespace openfab::cli {
namespace {

CancelToken gInterrupt;

extern "C" void onSignal(int) { gInterrupt.cancel(); }

}  // namespace

const CancelToken& interruptToken() {
  static const bool installed = [] {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    return true;
  }();
  (void)installed;
  return gInterrupt;
}

std::shared_ptr<fablet::FabletRuntime> fabletRuntimeFor(const std::filesystem::path& world, const std::string& device) {
  fablet::RuntimeOptions options;
  options.device = device;
  options.cacheRoot = openfl::defaultCacheRoot();
  auto runtime = std::make_shared<fablet::FabletRuntime>(std::move(options));
  if (const auto fablets = world::fabletFiles(world); !fablets.empty()) runtime->startAhead(fablets);
  return runtime;
}

void warnAboutShapes(const world::FabWorld& world) {
  for (const auto& s : world.shapes) {
    if (s.report.closed()) continue;
    std::fprintf(stderr,
                 "warning: shape '%s' (%s) is not closed: %s.\n"
                 "         It is voxelized by the parity rule; rows whose ray crosses it an odd number of\n"
                 "         times are left empty (docs/fab-format.md, \"Open and non-manifold meshes\").\n",
                 s.name.c_str(), s.path.string().c_str(), s.report.summary().c_str());
  }
}

std::string humanBytes(double bytes) {
  char buf[32];
  if (bytes >= 1024.0 * 1024 * 1024) std::snprintf(buf, sizeof buf, "%.2f GB", bytes / (1024.0 * 1024 * 1024));
  else std::snprintf(buf, sizeof buf, "%.1f MB", bytes / (1024.0 * 1024));
  return buf;
}

std::string humanCount(double count) {
  char buf[32];
  if (count >= 1e9) std::snprintf(buf, sizeof buf, "%.2f G", count / 1e9);
  else if (count >= 1e6) std::snprintf(buf, sizeof buf, "%.1f M", count / 1e6);
  else std::snprintf(buf, sizeof buf, "%.0f ", count);
  return buf;
}

std::string humanSeconds(double seconds) {
  char buf[32];
  if (seconds < 60) std::snprintf(buf, sizeof buf, "%.2f s", seconds);
  else std::snprintf(buf, sizeof buf, "%d:%02d", int(seconds) / 60, int(seconds) % 60);
  return buf;
}

}  // namespace openfab::cli
