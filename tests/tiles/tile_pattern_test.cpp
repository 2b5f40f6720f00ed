#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/tiles/tile_pattern.h"

namespace openfab::tiles {
namespace {

TEST(LevelZero, CountsMatchThePaper) {
  EXPECT_EQ(levelZeroCandidates(2, 3).size(), 8u);   // Fig. 7
  EXPECT_EQ(levelZeroCandidates(3, 3).size(), 16u);  // Fig. 8
  const auto two = levelZeroCandidates(2, 2);         // Fig. 6: 0..4 hard cells
  ASSERT_EQ(two.size(), 5u);
  for (std::size_t i = 0; i < two.size(); ++i) EXPECT_DOUBLE_EQ(two[i].hardFraction(), i / 4.0);
  EXPECT_EQ(two[2].cells, (std::vector<std::uint8_t>{1, 0, 0, 1}));  // the diagonal
  EXPECT_EQ(levelZeroCandidates(3, 2)[4].hardFraction(), 0.5);
}

TEST(LevelZero, IsotropicPatternsAreSymmetric) {
  for (const TilePattern& p : levelZeroCandidates(2, 3))
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) {
        EXPECT_EQ(p.at(x, y, 0), p.at(y, x, 0));      // diagonal mirror
        EXPECT_EQ(p.at(x, y, 0), p.at(2 - x, y, 0));  // vertical mirror
      }
}

TEST(Compose, ReplacesBasisCellsByInputPatterns) {
  const auto l0 = levelZeroCandidates(2, 2);
  const TilePattern p = compose(l0[2], l0[1], l0[3]);
  EXPECT_EQ(p.side, 4);
  EXPECT_EQ(p.level, 1);
  // Basis cell (0,0) is hard -> l0[3]; (1,0) soft -> l0[1].
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      EXPECT_EQ(p.at(x, y, 0), l0[3].at(x, y, 0));
      EXPECT_EQ(p.at(x + 2, y, 0), l0[1].at(x, y, 0));
    }
  EXPECT_DOUBLE_EQ(p.hardFraction(), (0.75 + 0.25) / 2);
}

}  // namespace
}  // namespace openfab::tiles
