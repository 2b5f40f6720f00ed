// MaterialComposition helpers (mixture.glsl) on the Vulkan device: set /
// add / scale / blend bookkeeping, normalisation to a full voxel, void for
// nothing positive, and the 16-material limit.
#include <gtest/gtest.h>

#include "tests/gpu/gpu_harness.h"

namespace openfab::gpu {
namespace {

// Runs `body` (building OflMixture m from p) and returns, per input,
// (count, amount of slot 3, amount of slot 7, overflow ? 1 : 0).
std::vector<glm::vec4> mixtureOf(const std::string& body, const std::vector<glm::vec4>& inputs) {
  return test::evaluate("OflMixture m = ofl_mixture_empty();\n" + body +
                            "\nresult = vec4(float(m.count), ofl_mixture_get(m, 3u), ofl_mixture_get(m, 7u),"
                            " m.overflow ? 1.0 : 0.0);",
                        inputs);
}

TEST(Mixture, MagicPostcardFrontFaceMixesWhiteAndBlack) {
  // mc.Set(white, L); mc.Set(black, 1 - L); then the engine normalises.
  const std::vector<glm::vec4> inputs = {{0.25f, 0, 0, 0}, {1.0f, 0, 0, 0}, {0.0f, 0, 0, 0}};
  const auto r = mixtureOf("ofl_mixture_set(m, 3u, p.x); ofl_mixture_set(m, 7u, 1.0 - p.x); ofl_mixture_normalize(m);",
                           inputs);
  EXPECT_EQ(r[0], glm::vec4(2, 0.25f, 0.75f, 0));
  EXPECT_EQ(r[1], glm::vec4(1, 1.0f, 0.0f, 0));  // black's zero amount is dropped
  EXPECT_EQ(r[2], glm::vec4(1, 0.0f, 1.0f, 0));
}

TEST(Mixture, AddScaleAndSetKeepOneEntryPerMaterial) {
  const auto r = mixtureOf(
      "ofl_mixture_add(m, 3u, 0.5); ofl_mixture_add(m, 3u, p.x); ofl_mixture_set(m, 7u, 4.0);"
      "ofl_mixture_set(m, 7u, 2.0); ofl_mixture_scale(m, 0.5);",
      {{1.5f, 0, 0, 0}});
  EXPECT_EQ(r[0], glm::vec4(2, 1.0f, 1.0f, 0));
}

TEST(Mixture, NothingPositiveIsVoid) {
  const auto r = mixtureOf("ofl_mixture_set(m, 3u, -1.0); ofl_mixture_set(m, 7u, 0.0); ofl_mixture_normalize(m);",
                           {{0, 0, 0, 0}});
  EXPECT_EQ(r[0], glm::vec4(0, 0, 0, 0));
}

TEST(Mixture, BlendInterpolatesPerMaterial) {
  const auto r = mixtureOf(
      "OflMixture a = ofl_mixture_single(3u); OflMixture b = ofl_mixture_single(7u);"
      "m = ofl_mixture_blend(a, b, p.x);",
      {{0.25f, 0, 0, 0}});
  EXPECT_EQ(r[0], glm::vec4(2, 0.75f, 0.25f, 0));
}

TEST(Mixture, SeventeenthMaterialOverflows) {
  const auto r = mixtureOf("for (uint s = 1u; s <= 17u; ++s) ofl_mixture_add(m, s, 1.0); ofl_mixture_normalize(m);",
                           {{0, 0, 0, 0}});
  EXPECT_EQ(r[0], glm::vec4(16, 1.0f / 16, 1.0f / 16, 1));
}

}  // namespace
}  // namespace openfab::gpu
