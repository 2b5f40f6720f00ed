#pragma once
// Shared by the fablet runtime tests: a runtime on the test device, and a
// whole render kept in memory.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet::test {

// The device $OPENFAB_TEST_DEVICE names, or the default choice.
inline std::shared_ptr<FabletRuntime> runtime(std::uint32_t loopLimit = openfl::abi::kDefaultLoopLimit,
                                              std::size_t voxelsPerDispatch = std::size_t(1) << 18) {
  RuntimeOptions options;
  if (const char* d = std::getenv("OPENFAB_TEST_DEVICE")) options.device = d;
  options.compile.loopLimit = loopLimit;
  options.voxelsPerDispatch = voxelsPerDispatch;
  return std::make_shared<FabletRuntime>(options);
}

// Renders `world` with its fablets on `threads` threads; the sink keeps
// every slice.
inline std::unique_ptr<testing::MemorySink> render(const world::FabWorld& world, int threads, const std::string& dither) {
  engine::RenderOptions options;
  options.threads = threads;
  options.dither = dither;
  options.stages = runtime()->stageFactory();
  auto sink = std::make_unique<testing::MemorySink>();
  engine::render(world, options, *sink);
  return sink;
}

// A render with threshold dithering and no support, and its statistics.
struct Rendered {
  std::unique_ptr<testing::MemorySink> sink;
  output::RenderStats stats;
};
inline Rendered renderThreshold(const world::FabWorld& world, std::size_t memoryBudgetBytes = engine::RenderOptions{}.memoryBudgetBytes) {
  engine::RenderOptions options;
  options.memoryBudgetBytes = memoryBudgetBytes;
  options.dither = "threshold";
  options.support = false;
  options.stages = runtime()->stageFactory();
  Rendered r{std::make_unique<testing::MemorySink>(), {}};
  r.stats = engine::render(world, options, *r.sink);
  return r;
}

// Writes a fablet written by a test to the temporary folder.
inline std::filesystem::path writeFablet(const std::string& file, const std::string& source) {
  const auto dir = std::filesystem::temp_directory_path() / "openfab_fablet_tests";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / file) << source;
  return dir / file;
}

}  // namespace openfab::fablet::test
