#include "core/gpu/texture_pyramid.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace openfab::gpu {
namespace {

std::uint32_t rgba(std::uint32_t r, std::uint32_t g, std::uint32_t b, std::uint32_t a) {
  return r | g << 8 | b << 16 | a << 24;
}

TEST(TexturePyramid, LevelsDownToOneTexel) {
  std::vector<std::uint32_t> texels(13 * 7, rgba(10, 20, 30, 40));
  TexturePyramid p = buildTexturePyramid("t", 13, 7, 1, texels);
  EXPECT_EQ(p.levels, 4u);  // 13x7, 6x3, 3x1, 1x1
  EXPECT_EQ(p.texels.size(), 13u * 7 + 6 * 3 + 3 * 1 + 1);
  // A flat image stays flat at every level.
  for (std::uint32_t t : p.texels) EXPECT_EQ(t, rgba(10, 20, 30, 40));
}

TEST(TexturePyramid, BoxFiltersWithRounding) {
  const std::vector<std::uint32_t> texels = {rgba(0, 255, 1, 0), rgba(255, 255, 2, 0), rgba(0, 0, 2, 0),
                                             rgba(255, 0, 2, 255)};
  TexturePyramid p = buildTexturePyramid("t", 2, 2, 1, texels);
  ASSERT_EQ(p.levels, 2u);
  // (0+255+0+255)/4 = 127.5 -> 128; 510/4 -> 128; 7/4 -> 2; 255/4 = 63.75 -> 64
  EXPECT_EQ(p.texels[4], rgba(128, 128, 2, 64));
}

TEST(TexturePyramid, VolumesHalveEveryAxis) {
  std::vector<std::uint32_t> texels(4 * 2 * 3);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = std::uint32_t(i);
  TexturePyramid p = buildTexturePyramid("v", 4, 2, 3, texels);
  EXPECT_EQ(p.levels, 3u);  // 4x2x3, 2x1x1, 1x1x1
  EXPECT_EQ(p.texels.size(), 24u + 2 + 1);
  EXPECT_EQ(levelSize(3, 1), 1u);
  EXPECT_EQ(levelSize(5, 9), 1u);
}

TEST(TexturePyramid, MinAndMaxKeepEveryTexelOfOddSizes) {
  // 3x1: the Box level averages texels 0 and 1 only; Min / Max take in the
  // third, so each level bounds all of level 0.
  const std::vector<std::uint32_t> texels = {rgba(10, 0, 0, 0), rgba(20, 0, 0, 0), rgba(200, 9, 0, 0)};
  EXPECT_EQ(buildTexturePyramid("t", 3, 1, 1, texels).texels[3], rgba(15, 0, 0, 0));
  EXPECT_EQ(buildTexturePyramid("t", 3, 1, 1, texels, PyramidFilter::Min).texels[3], rgba(10, 0, 0, 0));
  EXPECT_EQ(buildTexturePyramid("t", 3, 1, 1, texels, PyramidFilter::Max).texels[3], rgba(200, 9, 0, 0));
}

TEST(TexturePyramid, WrongSizesNameTheTexture) {
  try {
    buildTexturePyramid("fg", 4, 4, 1, std::vector<std::uint32_t>(15));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "fg");
  }
  EXPECT_THROW(buildTexturePyramid("bg", 0, 4, 1, {}), InputError);
}

}  // namespace
}  // namespace openfab::gpu
