#pragma once
// Where the preview's and the export's volume stages come from: the
// editor's latest good fablet builds made into an engine::StageFactory.
// The Studio's is the OpenFL fablet runtime (core/fablet), with the
// editor's builds taking precedence over the fablet files, so an edit is
// previewed before it is saved.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/engine/placed_object.h"
#include "core/fablet/fablet_runtime.h"
#include "ui/editor/fablet_compiler.h"

namespace openfab::ui {

// The latest good build of each fablet file the world uses.
using FabletBuilds = std::map<std::filesystem::path, std::shared_ptr<const FabletBuild>>;

// One fablet runtime for the whole session, so its compile cache and its
// compute device (`deviceSelector`, gpu::chooseDevice; empty: the best
// one, opened when a fablet first needs it) are shared by every preview
// and export. Compiled fablets are also cached on disk
// (openfl::defaultCacheRoot()), as the command line does. Binding and
// evaluation errors (InputError, GpuError) come out of the render that
// uses the factory, where the preview reports them.
class FabletRuntime {
 public:
  explicit FabletRuntime(std::shared_ptr<fablet::FabletRuntime> runtime) : runtime_(std::move(runtime)) {}
  // The stages of a render, with `builds` over the fablet files.
  engine::StageFactory operator()(const FabletBuilds& builds) const;
  // Starts the driver's compile of a new build's kernels on another
  // thread, where the preview would otherwise wait for it until the print
  // is placed (fablet::FabletRuntime::compileAhead).
  void compileAhead(const FabletBuild& build) const { runtime_->compileAhead(build.compiled); }

 private:
  std::shared_ptr<fablet::FabletRuntime> runtime_;
};

FabletRuntime openflFabletRuntime(const std::string& deviceSelector);

}  // namespace openfab::ui
