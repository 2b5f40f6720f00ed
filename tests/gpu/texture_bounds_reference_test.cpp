// textureBounds (the interval sampler) really bounds every filtered sample
// in its uv box, and is tighter than the trivial [0, 1].
#include <random>

#include <gtest/gtest.h>

#include "core/gpu/reference/texture.h"
#include "core/gpu/texture_pyramid.h"
#include "tests/gpu/texture_bounds_fixture.h"

namespace openfab::gpu::reference {
namespace {

class TextureBoundsReference : public ::testing::TestWithParam<Wrap> {};

TEST_P(TextureBoundsReference, EverySampleInTheBoxLiesWithinTheBounds) {
  const test::BoundsFixture fixture(13, 7, GetParam());
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int tight = 0;
  for (const test::BoundsQuery& q : fixture.queries(300)) {
    const ColorRange range = textureBounds(fixture.bounds(), q.uvLo, q.uvHi, q.maxLod);
    for (int s = 0; s < 40; ++s) {
      const glm::vec2 uv = q.uvLo + (q.uvHi - q.uvLo) * glm::vec2(unit(rng), unit(rng));
      const glm::vec4 v = textureLod(fixture.texture(), uv, q.maxLod * unit(rng));
      for (int c = 0; c < 4; ++c) {
        ASSERT_GE(v[c], range.lo[c] - 1e-6f) << "box " << q.uvLo.x << "," << q.uvLo.y << " lod " << q.maxLod;
        ASSERT_LE(v[c], range.hi[c] + 1e-6f) << "box " << q.uvLo.x << "," << q.uvLo.y << " lod " << q.maxLod;
      }
    }
    tight += range.hi.x - range.lo.x < 0.9f;
  }
  EXPECT_GT(tight, 30);  // small boxes at fine levels get useful bounds
}

TEST(TextureBoundsReference, FlatTexturesHaveExactBounds) {
  std::vector<std::uint32_t> flat(6 * 5, 0x40302010u);
  const TexturePyramid lo = buildTexturePyramid("flat", 6, 5, 1, flat, PyramidFilter::Min);
  const TexturePyramid hi = buildTexturePyramid("flat", 6, 5, 1, flat, PyramidFilter::Max);
  std::vector<std::uint32_t> texels = lo.texels;
  texels.insert(texels.end(), hi.texels.begin(), hi.texels.end());
  const TextureBounds t{texels, 0, std::uint32_t(lo.texels.size()), 6, 5, lo.levels, Wrap::Repeat};
  const ColorRange r = textureBounds(t, {-0.3f, 0.2f}, {0.9f, 0.4f}, 2.0f);
  EXPECT_EQ(r.lo, glm::vec4(0x10, 0x20, 0x30, 0x40) / 255.0f);
  EXPECT_EQ(r.hi, r.lo);
  const ColorRange wild = textureBounds(t, {0.0f, 0.0f}, {1e9f, 1.0f}, 0.0f);
  EXPECT_EQ(wild.lo, glm::vec4(0.0f));
  EXPECT_EQ(wild.hi, glm::vec4(1.0f));
}

INSTANTIATE_TEST_SUITE_P(Wraps, TextureBoundsReference, ::testing::Values(Wrap::Repeat, Wrap::Clamp),
                         [](const auto& info) { return info.param == Wrap::Repeat ? "Repeat" : "Clamp"; });

}  // namespace
}  // namespace openfab::gpu::reference
