#include <gtest/gtest.h>

#include "core/dither/dither_quality.h"
#include "core/dither/error_diffusion_ditherer.h"
#include "mixture_fixtures.h"

namespace openfab::dither {
namespace {

using testing::Mixture;

TEST(DitherQuality, ReportsTargetAchievedAndWindowErrors) {
  // 16x8 voxels, 8 layers of 50/50; everything printed as slot 1 in the
  // left 8x8 window and half/half in the right one.
  testing::TestPrint p{16, 8, 8, 2, nullptr};
  p.mixture = [](int, int, int) { return Mixture{{1, 2}, {0.5f, 0.5f}}; };
  std::vector<std::uint8_t> slots(16 * 8 * 8);
  for (std::size_t v = 0; v < slots.size(); ++v) slots[v] = (v % 16 < 8) ? 1 : (v % 2 ? 1 : 2);
  DitherQuality q;
  for (int z = 0; z < 8; z += 3) {
    const int layers = std::min(3, 8 - z);
    q.addSlab(testing::slabGrid(p, z, layers), {16, 8, layers, z},
              std::span(slots).subspan(z * 128, layers * 128));
  }
  q.finish();
  const auto m = q.materials();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].slot, 1);
  EXPECT_DOUBLE_EQ(m[0].targetFraction, 0.5);
  EXPECT_DOUBLE_EQ(m[0].achievedFraction, 0.75);
  // Left windows are off by 0.5, right ones exact: mean 0.25.
  EXPECT_DOUBLE_EQ(m[0].localError2d, 0.25);
  EXPECT_DOUBLE_EQ(m[1].localError3d, 0.25);
  const nlohmann::json j = q.toJson();
  EXPECT_EQ(j["voxels"], 1024);
  EXPECT_DOUBLE_EQ(j["localError8x8"].get<double>(), 0.25);
}

TEST(DitherQuality, ErrorDiffusionBeatsThresholdLocally) {
  const testing::TestPrint ball = testing::gradedBall(32);
  DitherQuality diffused, thresholded;
  ErrorDiffusionDitherer fs(DiffusionMode::Layer);
  ThresholdDitherer th;
  testing::ditherPrint(fs, ball, 8, &diffused);
  testing::ditherPrint(th, ball, 8, &thresholded);
  EXPECT_LT(diffused.toJson()["localError8x8"].get<double>(), 0.5 * thresholded.toJson()["localError8x8"].get<double>());
}

}  // namespace
}  // namespace openfab::dither
