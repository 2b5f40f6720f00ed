#include "ui/preview/fablet_runtime.h"

#include "core/openfl/fablet_cache.h"

namespace openfab::ui {
namespace {

fablet::FabletOverrides fabletOverrides(const FabletBuilds& builds) {
  fablet::FabletOverrides overrides;
  for (const auto& [path, build] : builds) overrides.emplace(path, build->compiled);
  return overrides;
}

}  // namespace

engine::StageFactory FabletRuntime::operator()(const FabletBuilds& builds) const {
  return runtime_->stageFactory(fabletOverrides(builds));
}

FabletRuntime openflFabletRuntime(const std::string& deviceSelector) {
  fablet::RuntimeOptions options;
  options.device = deviceSelector;
  options.cacheRoot = openfl::defaultCacheRoot();
  return FabletRuntime(std::make_shared<fablet::FabletRuntime>(std::move(options)));
}

}  // namespace openfab::ui
