#pragma once
// Where the preview's and the export's volume stages come from: a function
// from the editor's latest good fablet builds to an engine::StageFactory.
// The Studio's is the OpenFL fablet runtime (core/fablet), with the
// editor's builds taking precedence over the fablet files, so an edit is
// previewed before it is saved.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/engine/placed_object.h"
#include "ui/editor/fablet_compiler.h"

namespace openfab::ui {

// The latest good build of each fablet file the world uses.
using FabletBuilds = std::map<std::filesystem::path, std::shared_ptr<const FabletBuild>>;
using FabletRuntime = std::function<engine::StageFactory(const FabletBuilds&)>;

// One fablet runtime for the whole session, so its compile cache and its
// compute device (`deviceSelector`, gpu::chooseDevice; empty: the best
// one, opened when a fablet first needs it) are shared by every preview
// and export. Compiled fablets are also cached on disk
// (openfl::defaultCacheRoot()), as the command line does. Binding and
// evaluation errors (InputError, GpuError) come out of the render that
// uses the factory, where the preview reports them.
FabletRuntime openflFabletRuntime(const std::string& deviceSelector);

}  // namespace openfab::ui
