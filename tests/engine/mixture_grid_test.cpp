#include <gtest/gtest.h>

#include <limits>
#include <span>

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

TEST(MixtureGrid, SharesAreRoundedToHalfAStepAndSumToExactlyOne) {
  // Thirds and an uneven split: each share within half of 2^-15 of its
  // normalised value (the largest, which takes the rest, within a step),
  // and the shares of a voxel add up to exactly 1.
  MixtureGrid g(2, 4);
  const MaterialSlot slots[] = {1, 2, 3, 4};
  const float thirds[] = {1.0f, 1.0f, 1.0f};
  const float uneven[] = {0.013f, 0.31f, 0.2f, 0.477f};
  g.set(0, std::span(slots, 3), thirds);
  g.set(1, slots, uneven);
  const float total = 0.013f + 0.31f + 0.2f + 0.477f;
  for (std::size_t v = 0; v < 2; ++v) {
    float sum = 0;
    for (int e = 0; e < g.size(v); ++e) {
      const float expected = v == 0 ? 1.0f / 3 : uneven[e] / total;
      EXPECT_NEAR(g.quantities(v)[e], expected, 1.0 / 32768) << v << " " << e;
      sum += g.quantities(v)[e];
    }
    EXPECT_EQ(sum, 1.0f) << v;
  }
}

TEST(MixtureGrid, TwoMaterialsSplitByTheSmallerShare) {
  // Two materials take one rounded share, the smaller one's; the larger
  // (the first on a tie) takes the rest, in either order. An infinite
  // amount takes the whole voxel, and a NaN share (infinite over
  // infinite) takes nothing.
  const float inf = std::numeric_limits<float>::infinity();
  const struct {
    float a, b;
    std::uint32_t unitsA;
  } cases[] = {{3, 1, 24576}, {1, 3, 8192}, {1, 1, 16384}, {1, 32767, 1}, {inf, 1, 32768}, {inf, inf, 32768}};
  MixtureGrid g(1, 2);
  const MaterialSlot slots[] = {4, 9};
  for (const auto& c : cases) {
    const float amounts[] = {c.a, c.b};
    g.set(0, slots, amounts);
    ASSERT_EQ(g.size(0), 2) << c.a << " " << c.b;
    EXPECT_EQ(g.quantities(0).units(0), c.unitsA) << c.a << " " << c.b;
    EXPECT_EQ(g.quantities(0).units(1), Shares::kUnits - c.unitsA) << c.a << " " << c.b;
  }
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

TEST(MixtureGrid, CopiesARunOfVoxelsAsTheyAre) {
  // The same capacity copies the run at once, a smaller one voxel by
  // voxel; both must read back every voxel as the source holds it.
  MixtureGrid from(6, 3);
  const MaterialSlot slots[] = {3, 9, 4};
  const float amounts[] = {0.2f, 0.6f, 0.1f};
  from.set(1, slots, amounts);
  from.set(2, std::span(slots, 2), std::span(amounts, 2));
  from.setSingle(3, 7);
  from.set(4, std::span(slots + 1, 2), std::span(amounts + 1, 2));
  for (int capacity : {3, 2}) {
    MixtureGrid to(5, capacity);
    to.fillSingle(0, 5, 5);
    to.copy(1, from, 2, 3);  // voxels 2, 3, 4 into 1, 2, 3
    EXPECT_EQ(to.size(0), 1);
    EXPECT_EQ(to.materials(0)[0], 5);
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(to.size(1 + k), from.size(2 + k)) << capacity << " " << k;
      for (int e = 0; e < from.size(2 + k); ++e) {
        EXPECT_EQ(to.materials(1 + k)[e], from.materials(2 + k)[e]);
        EXPECT_EQ(to.quantities(1 + k)[e], from.quantities(2 + k)[e]);
      }
    }
    EXPECT_EQ(to.materials(4)[0], 5);
  }
}

TEST(MixtureGrid, TheUnstoredLastShareIsWhatTheOthersLeave) {
  // A voxel's last share is not stored: it must read back whole for a
  // single material, whatever the capacity, and as the rest of a mixture
  // after a voxel with other shares was overwritten.
  for (int capacity : {1, 2, 5}) {
    MixtureGrid g(3, capacity);
    g.fillSingle(0, 3, 4);
    for (std::size_t v = 0; v < 3; ++v) {
      ASSERT_EQ(g.size(v), 1);
      EXPECT_EQ(g.quantities(v).units(0), Shares::kUnits) << capacity;
    }
    if (capacity < 2) continue;
    const MaterialSlot slots[] = {1, 2};
    const float amounts[] = {0.25f, 0.75f};
    g.set(1, slots, amounts);
    EXPECT_EQ(g.quantities(1).units(0), Shares::kUnits / 4);
    EXPECT_EQ(g.quantities(1).units(1), 3 * Shares::kUnits / 4);
    g.setSingle(1, 6);
    EXPECT_EQ(g.quantities(1).units(0), Shares::kUnits) << capacity;
  }
  EXPECT_LT(MixtureGrid::bytesPerVoxel(2), 1 + 2 * 3);  // the last share is not stored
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

TEST(MixtureGrid, SetTwoGivesWhatSetGivesForTwoEntries) {
  // Every kind of pair: both kept (either larger, ties, a sum that is not
  // 1), one dropped (zero, negative, NaN, void slot), both dropped,
  // infinities, and grids that keep one, two or three materials a voxel.
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float values[] = {0.3f, 0.7f, 0.5f, 1.0f, 1e-7f, 0.0f, -0.2f, nan, inf, 2.5f, 0.49999f};
  const MaterialSlot slotPairs[][2] = {{1, 2}, {5, 3}, {0, 4}, {4, 0}};
  int compared = 0;
  for (const int capacity : {1, 2, 3})
    for (const auto& ab : slotPairs)
      for (const float qa : values)
        for (const float qb : values) {
          MixtureGrid viaSet(1, capacity), viaTwo(1, capacity);
          const float q[] = {qa, qb};
          viaSet.set(0, ab, q);
          viaTwo.setTwo(0, ab[0], qa, ab[1], qb);
          ASSERT_EQ(viaTwo.size(0), viaSet.size(0)) << capacity << " " << qa << " " << qb;
          for (int i = 0; i < viaSet.size(0); ++i) {
            EXPECT_EQ(viaTwo.materials(0)[i], viaSet.materials(0)[i]);
            EXPECT_EQ(viaTwo.quantities(0).units(i), viaSet.quantities(0).units(i)) << qa << " " << qb;
          }
          ++compared;
        }
  EXPECT_EQ(compared, 3 * 4 * 11 * 11);
}

}  // namespace
}  // namespace openfab::engine
