#pragma once
// Where volume stages come from. Constant materials are the engine's own
// (engine::makeConstantStage). Fablet objects need the fablet runtime
// (issue 3: OpenFL kernels on Vulkan); it plugs in here as a function from
// the editor's current fablet builds to a stage factory. Without one,
// fablet objects are reported by the engine as needing the runtime.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include "core/engine/placed_object.h"
#include "ui/editor/fablet_compiler.h"

namespace openfab::ui {

// The latest good build of each fablet file the world uses.
using FabletBuilds = std::map<std::filesystem::path, std::shared_ptr<const FabletBuild>>;
using FabletRuntime = std::function<engine::StageFactory(const FabletBuilds&)>;

// Constant materials only.
inline FabletRuntime constantMaterialRuntime() {
  return [](const FabletBuilds&) { return engine::StageFactory(engine::makeConstantStage); };
}

}  // namespace openfab::ui
