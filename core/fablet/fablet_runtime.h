#pragma once
// The fablet runtime: turns an object's fablet binding into its volume
// stage. It compiles the fablet (or takes the compiled fablet from the
// content-hash cache, thesis chapter 5's staged compilation), binds the
// uniforms, materials and textures the fab world gives, prepares nearest-
// surface queries when the fablet uses them, and opens the compute device
// the first time a fablet needs it: worlds without fablets never touch
// Vulkan.
//
// stageFactory() is the engine::StageFactory the CLI, the exporter and the
// Studio render with; objects without a fablet get the standard stages
// (constant materials, property-field grading).
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/engine/placed_object.h"
#include "core/gpu/device.h"
#include "core/openfl/compiler.h"

namespace openfab::fablet {

struct RuntimeOptions {
  std::string device;                 // selector for gpu::chooseDevice; empty: the best device
  std::filesystem::path cacheRoot;    // empty: no disk cache (compile in memory)
  openfl::CompileOptions compile;
  std::size_t voxelsPerDispatch = std::size_t(1) << 18;
};

// Compiled fablets by source path that override what the files say (the
// Studio's editor buffers, last good build).
using FabletOverrides = std::map<std::filesystem::path, std::shared_ptr<const openfl::CompiledFablet>>;

// Create with std::make_shared: factories share ownership of the runtime.
class FabletRuntime : public std::enable_shared_from_this<FabletRuntime> {
 public:
  explicit FabletRuntime(RuntimeOptions options = {});

  // Thread-safe; the factory keeps the runtime alive.
  engine::StageFactory stageFactory(FabletOverrides overrides = {});

  // The device fablets run on, opened on first use. Throws GpuError when
  // there is no usable Vulkan device.
  std::shared_ptr<gpu::Device> device();
  // Starts, on other threads, what the first stages will wait for, for a
  // one-shot run (`openfab render`, `openfab export`) that knows the
  // fablets its world binds (world::fabletFiles) and has the world's meshes
  // to read meanwhile: opening the device (a Vulkan instance loads every
  // installed driver, 75 ms of the 12-inch amber's first slice) and
  // compiling each fablet or loading it from the cache (glslang's first
  // compile in a process builds its built-in symbol tables, 0.15 s of one
  // core, and a second compile waits for them). device() and the stages
  // wait for these and throw what they threw.
  void startAhead(const std::vector<std::filesystem::path>& fablets);

  // Starts, on another thread, the driver's compile of a fablet's kernels
  // (compileKernels), for the stages a render will make from it: the
  // Studio's preview after an edit, whose first slice otherwise waited for
  // the compile until the print was placed. A failure here is left to
  // those stages, which meet it again and report it.
  void compileAhead(std::shared_ptr<const openfl::CompiledFablet> fablet);

  std::unique_ptr<engine::VolumeStage> makeStage(const world::FabWorld& world, const world::Object& object,
                                                 const FabletOverrides& overrides);

 private:
  std::shared_ptr<const openfl::CompiledFablet> compiled(const std::filesystem::path& path,
                                                         const FabletOverrides& overrides);
  // The fablet file compiled, or found in the caches.
  std::shared_ptr<const openfl::CompiledFablet> compileFile(const std::filesystem::path& path);

  RuntimeOptions options_;
  std::mutex mutex_;
  std::shared_ptr<gpu::Device> device_;
  std::future<std::shared_ptr<gpu::Device>> opening_;  // startAhead's, until device() takes it
  std::map<std::string, std::shared_ptr<const openfl::CompiledFablet>> bySource_;  // in-memory compile cache
  // startAhead's compiles by fablet file. Last, so that destroying the
  // runtime waits for them before the members they use go.
  std::map<std::filesystem::path, std::shared_future<std::shared_ptr<const openfl::CompiledFablet>>> ahead_;
  std::vector<std::future<void>> kernelsAhead_;  // compileAhead's, guarded by mutex_
};

}  // namespace openfab::fablet
