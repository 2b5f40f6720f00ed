// The same world gives the same slices whatever the thread count.
#include <gtest/gtest.h>

#include "core/geometry/mesh_reader.h"
#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

TEST(Determinism, OneAndTwoThreadsGiveIdenticalSlices) {
  auto w = testing::emptyWorld(300, 0.05, {60, 60, 60});
  auto bunny = geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/meshes/bunny-closed-6k.obj");
  auto b = bunny.bounds();
  for (auto& p : bunny.positions) p = (p - b.lo) * (30.0 / (b.hi - b.lo).z) + glm::dvec3(5, 5, 0);
  testing::addObject(w, "bunny", std::move(bunny), 1, 0);
  testing::addObject(w, "core", testing::sphereMesh({18, 18, 12}, 6, 64), 2, 1);
  testing::MemorySink one, two;
  engine::RenderOptions options;
  options.threads = 1;
  options.memoryBudgetBytes = 8 << 20;  // several slabs
  engine::render(w, options, one);
  options.threads = 2;
  engine::render(w, options, two);
  ASSERT_EQ(one.layers().size(), two.layers().size());
  EXPECT_TRUE(one.layers() == two.layers());
  EXPECT_GT(one.count(2), 0);
}

}  // namespace
}  // namespace openfab
