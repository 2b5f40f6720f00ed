#pragma once
// Shared by the fablet runtime tests: a runtime on the test device, and a
// whole render kept in memory.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/world/shape_attributes.h"
#include "core/world/transform.h"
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

// A 20 x 20 mm MagicPostcard `thicknessMm` thick at 100 DPI, 0.1 mm
// layers, 1 mm above the plate: the back face's relief grows downwards by
// up to its 1 mm bound, all of it in the border, which touches the plate.
inline world::FabWorld postcardWorld(double thicknessMm) {
  const std::string samples = OPENFAB_SAMPLES;
  world::FabWorld w = testing::emptyWorld(100, 0.1, {40, 40, 10});
  w.textures.push_back({"spot", samples + "/meshes/spot_texture.png", 1024, 1024, 3});
  geometry::TriangleMesh card = testing::boxMesh({0, 0, 0}, {20, 20, thicknessMm});
  world::applyAttributeRules(nlohmann::json::parse(R"({"uv": {"project": "xy"},
      "face": {"by_normal": [[0, 0, 1], [0, 0, -1]], "otherwise": 2}})"),
                             "card", card);
  world::Object o;
  o.name = "postcard";
  o.shape = w.addShape("card", std::move(card));
  o.transform = world::composeTransform(glm::dvec3(1), glm::dvec3(0), {5, 5, 1});
  o.fablet = world::FabletBinding{
      samples + "/fablets/MagicPostcard.ofl",
      {{"border", {0.05, 0.05}}, {"textureDepth", 0.3}, {"maxThickness", 1.0}, {"fg", "spot"}, {"bg", "spot"},
       {"white", "a"}, {"black", "b"}},
      std::nullopt};
  w.addObject(o);
  return w;
}

}  // namespace openfab::fablet::test
