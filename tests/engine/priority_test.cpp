// Object priority: CSG union and difference (thesis §4.1).
#include <gtest/gtest.h>

#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

using testing::MemorySink;

std::int64_t voxelsOfSphereAlone() {
  auto w = testing::emptyWorld(400, 0.04, {40, 40, 40});
  testing::addObject(w, "sphere", testing::sphereMesh({15, 15, 15}, 5, 96), 2);
  MemorySink sink;
  engine::render(w, {}, sink);
  return sink.count(2);
}

TEST(Priority, HigherPrioritySphereInsideCubeKeepsItsMaterial) {
  auto w = testing::emptyWorld(400, 0.04, {40, 40, 40});
  testing::addObject(w, "cube", testing::boxMesh({5.01, 5.01, 5.01}, {25.01, 25.01, 25.01}), 1, 0);
  testing::addObject(w, "sphere", testing::sphereMesh({15, 15, 15}, 5, 96), 2, 1);
  MemorySink sink;
  engine::render(w, {}, sink);
  const std::int64_t sphere = voxelsOfSphereAlone();
  EXPECT_EQ(sink.count(2), sphere);

  auto cubeOnly = testing::emptyWorld(400, 0.04, {40, 40, 40});
  testing::addObject(cubeOnly, "cube", testing::boxMesh({5.01, 5.01, 5.01}, {25.01, 25.01, 25.01}), 1, 0);
  MemorySink cubeSink;
  engine::render(cubeOnly, {}, cubeSink);
  // Difference: the cube lost exactly the sphere's voxels.
  EXPECT_EQ(sink.count(1), cubeSink.count(1) - sphere);
}

TEST(Priority, LowerPrioritySphereInsideCubeIsHidden) {
  auto w = testing::emptyWorld(400, 0.04, {40, 40, 40});
  testing::addObject(w, "cube", testing::boxMesh({5.01, 5.01, 5.01}, {25.01, 25.01, 25.01}), 1, 1);
  testing::addObject(w, "sphere", testing::sphereMesh({15, 15, 15}, 5, 96), 2, 0);
  MemorySink sink;
  engine::render(w, {}, sink);
  EXPECT_EQ(sink.count(2), 0);
}

TEST(Priority, EqualPriorityGoesToTheEarlierObject) {
  auto w = testing::emptyWorld(400, 0.04, {40, 40, 40});
  testing::addObject(w, "sphere", testing::sphereMesh({15, 15, 15}, 5, 96), 2, 0);
  testing::addObject(w, "cube", testing::boxMesh({5.01, 5.01, 5.01}, {25.01, 25.01, 25.01}), 1, 0);
  MemorySink sink;
  engine::render(w, {}, sink);
  EXPECT_EQ(sink.count(2), voxelsOfSphereAlone());
}

}  // namespace
}  // namespace openfab
