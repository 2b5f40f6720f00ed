#include <gtest/gtest.h>

#include "core/engine/mixture.h"

namespace openfab::engine {
namespace {

TEST(MixtureGrid, SetDropsEmptyEntriesAndNormalises) {
  MixtureGrid g(4, 3);
  for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(g.size(v), 0);  // a new grid is void
  const MaterialSlot slots[] = {2, 0, 5, 7};
  const float amounts[] = {1.0f, 3.0f, 3.0f, 0.0f};
  g.set(1, slots, amounts);  // slot 0 (void) and the zero amount go
  ASSERT_EQ(g.size(1), 2);
  EXPECT_EQ(g.materials(1)[0], 2);
  EXPECT_EQ(g.materials(1)[1], 5);
  EXPECT_FLOAT_EQ(g.quantities(1)[0], 0.25f);
  EXPECT_FLOAT_EQ(g.quantities(1)[1], 0.75f);
  const float none[] = {0.0f, 0.0f, 0.0f, 0.0f};
  g.set(2, slots, none);
  EXPECT_EQ(g.size(2), 0);
}

TEST(MixtureGrid, CopyKeepsAVoxelAsItIs) {
  MixtureGrid wide(3, 4), narrow(2, 2);
  const MaterialSlot slots[] = {3, 9};
  const float amounts[] = {0.2f, 0.6f};
  wide.set(2, slots, amounts);
  narrow.copy(1, wide, 2);
  ASSERT_EQ(narrow.size(1), 2);
  EXPECT_EQ(narrow.materials(1)[1], 9);
  EXPECT_EQ(narrow.quantities(1)[0], wide.quantities(2)[0]);  // bit for bit
  EXPECT_EQ(narrow.quantities(1)[1], wide.quantities(2)[1]);
  narrow.copy(0, wide, 0);  // a void voxel
  EXPECT_EQ(narrow.size(0), 0);
}

TEST(MixtureGrid, ResizeKeepsNewVoxelsVoid) {
  MixtureGrid g(2, 2);
  const MaterialSlot slot[] = {1};
  const float one[] = {1.0f};
  g.set(1, slot, one);
  g.resize(1);
  g.resize(6);
  for (std::size_t v = 1; v < 6; ++v) EXPECT_EQ(g.size(v), 0) << v;
}

}  // namespace
}  // namespace openfab::engine
