#pragma once
// Shared by the fablet runtime tests: a runtime on the test device, and a
// whole render kept in memory.
#include <cstdlib>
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

}  // namespace openfab::fablet::test
