#include "ui/preview/fablet_runtime.h"

#include "core/fablet/fablet_runtime.h"
#include "core/openfl/fablet_cache.h"

namespace openfab::ui {
namespace {

fablet::FabletOverrides fabletOverrides(const FabletBuilds& builds) {
  fablet::FabletOverrides overrides;
  for (const auto& [path, build] : builds) overrides.emplace(path, build->compiled);
  return overrides;
}

}  // namespace

FabletRuntime openflFabletRuntime(const std::string& deviceSelector) {
  fablet::RuntimeOptions options;
  options.device = deviceSelector;
  options.cacheRoot = openfl::defaultCacheRoot();
  auto runtime = std::make_shared<fablet::FabletRuntime>(std::move(options));
  return [runtime](const FabletBuilds& builds) { return runtime->stageFactory(fabletOverrides(builds)); };
}

}  // namespace openfab::ui
