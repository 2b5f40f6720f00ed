// Support material appears exactly below overhangs (thesis Fig. 6-2).
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

world::FabWorld tShape() {
  auto w = testing::emptyWorld(254, 0.1, {20, 20, 20});  // 0.1 mm voxels
  w.addMaterial(9, "support", {128, 128, 128});
  w.printer.supportMaterialId = 9;
  // Stem 2 x 2 mm from the plate to 5 mm, bar 8 x 2 mm from 5 to 6 mm.
  testing::addObject(w, "stem", testing::boxMesh({9.013, 9.013, 0}, {11.013, 11.013, 5.013}), 1);
  testing::addObject(w, "bar", testing::boxMesh({6.013, 9.013, 5.013}, {14.013, 11.013, 6.013}), 1);
  return w;
}

// Checks every column of a render: support fills exactly the empty voxels
// below the column's highest part voxel (material slot 1), and returns how
// many voxels it filled. A column whose top surface lies less than a voxel
// above its bottom one (at a curved part's silhouette) holds no part voxel
// but may hold support below the sliver: `slivers` counts them.
std::int64_t expectSupportExactlyBelowParts(const world::FabWorld& w, const testing::MemorySink& sink,
                                            int* slivers = nullptr) {
  const int supportSlot = w.printer.slotOf(9);
  const auto& info = sink.info();
  std::int64_t support = 0;
  for (int y = 0; y < info.height; ++y)
    for (int x = 0; x < info.width; ++x) {
      const int i = x + int(info.originVoxel[0]), j = y + int(info.originVoxel[1]);
      int top = -1;  // highest part voxel of the column
      for (const auto& [k, layer] : sink.layers())
        if (sink.at(i, j, k) == 1) top = std::max(top, k);
      if (top < 0 && slivers) {
        for (const auto& [k, layer] : sink.layers())
          if (sink.at(i, j, k) == supportSlot) {
            ++*slivers;
            break;
          }
        continue;
      }
      for (const auto& [k, layer] : sink.layers()) {
        const int slot = sink.at(i, j, k);
        if (slot == supportSlot) {
          ++support;
          EXPECT_LT(k, top) << "support above the part at column " << i << "," << j;
        } else if (slot == 0) {
          EXPECT_GE(k, top) << "empty voxel under material at column " << i << "," << j << " layer " << k;
        }
      }
    }
  return support;
}

TEST(Support, FillsExactlyTheEmptyVoxelsBelowTheOverhang) {
  const auto w = tShape();
  testing::MemorySink sink;
  engine::render(w, {}, sink);
  // The overhang is the bar minus the stem: (80 - 20) x 20 columns, each
  // with the 50 layers below the bar.
  EXPECT_EQ(expectSupportExactlyBelowParts(w, sink), 60 * 20 * 50);
  EXPECT_EQ(sink.count(1), 20 * 20 * 50 + 80 * 20 * 10);
}

TEST(Support, ReachesTheCurvedUndersideOfAFloatingSphereExactly) {
  // Every triangle of the sphere is tilted, so each column's top comes
  // from the exact crossing stepped along the map's rows, which must agree
  // with where voxelization puts the part's highest voxel.
  auto w = testing::emptyWorld(254, 0.1, {20, 20, 20});
  w.addMaterial(9, "support", {128, 128, 128});
  w.printer.supportMaterialId = 9;
  testing::addObject(w, "ball", testing::sphereMesh({10.013, 9.971, 6.037}, 3.3, 24), 1);
  testing::MemorySink sink;
  engine::render(w, {}, sink);
  int slivers = 0;
  // About pi 33^2 columns of support under the ball, 3.3 mm of which the
  // lowest is 2.7 mm above the plate.
  EXPECT_GT(expectSupportExactlyBelowParts(w, sink, &slivers), 3400 * 27);
  EXPECT_LT(slivers, 20);
}

TEST(Support, CanBeSwitchedOff) {
  const auto w = tShape();
  testing::MemorySink sink;
  engine::RenderOptions options;
  options.support = false;
  engine::render(w, options, sink);
  EXPECT_EQ(sink.count(w.printer.slotOf(9)), 0);
}

TEST(Support, APrintTallerThanTheSupportMapHoldsIsRefusedByName) {
  // 70 000 layers of 1 um: more than a 16-bit support height can count.
  auto w = testing::emptyWorld(254, 0.001, {20, 20, 80});
  w.addMaterial(9, "support", {128, 128, 128});
  w.printer.supportMaterialId = 9;
  testing::addObject(w, "post", testing::boxMesh({9.013, 9.013, 0}, {11.013, 11.013, 70.0}), 1);
  testing::MemorySink sink;
  try {
    engine::render(w, {}, sink);
    ADD_FAILURE() << "rendered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("render.support"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("70000 layers"), std::string::npos) << e.what();
  }
  // Without support it is only tall.
  engine::RenderOptions options;
  options.support = false;
  options.layers = std::pair{69990, 69999};
  engine::render(w, options, sink);
  EXPECT_EQ(sink.count(1), 20 * 20 * 10);
}

}  // namespace
}  // namespace openfab
