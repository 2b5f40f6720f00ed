#include "core/gpu/reference/ramp.h"

#include <gtest/gtest.h>

#include "core/common/error.h"

namespace openfab::gpu::reference {
namespace {

const float kPositions[] = {0.0f, 0.5f, 0.5f, 1.0f};
const float kValues[] = {1.0f, 3.0f, 10.0f, 20.0f};

TEST(RampReference, TwoEdgeRamps) {
  EXPECT_EQ(rampLinear(0.25f, 0.0f, 1.0f), 0.25f);
  EXPECT_EQ(rampLinear(-1.0f, 0.0f, 1.0f), 0.0f);
  EXPECT_EQ(rampLinear(2.0f, 0.0f, 1.0f), 1.0f);
  EXPECT_EQ(rampSmooth(0.5f, 0.0f, 2.0f), 0.15625f);  // t = 1/4: 3t^2 - 2t^3
  EXPECT_EQ(rampSmooth(0.3f, 0.3f, 0.3f), 1.0f);      // zero width: a step
  EXPECT_EQ(rampSmooth(0.29f, 0.3f, 0.3f), 0.0f);
}

TEST(RampReference, LinearValueRampInterpolatesBetweenStops) {
  EXPECT_EQ(valueRamp(-1.0f, kPositions, kValues, RampInterpolation::Linear), 1.0f);
  EXPECT_EQ(valueRamp(0.25f, kPositions, kValues, RampInterpolation::Linear), 2.0f);
  EXPECT_EQ(valueRamp(0.5f, kPositions, kValues, RampInterpolation::Linear), 10.0f);  // jump at a doubled stop
  EXPECT_EQ(valueRamp(0.75f, kPositions, kValues, RampInterpolation::Linear), 15.0f);
  EXPECT_EQ(valueRamp(5.0f, kPositions, kValues, RampInterpolation::Linear), 20.0f);
}

TEST(RampReference, StepAndSmoothInterpolation) {
  EXPECT_EQ(valueRamp(0.49f, kPositions, kValues, RampInterpolation::Step), 1.0f);
  EXPECT_EQ(valueRamp(0.99f, kPositions, kValues, RampInterpolation::Step), 10.0f);
  EXPECT_EQ(valueRamp(0.125f, kPositions, kValues, RampInterpolation::Smooth), 1.0f + 2.0f * 0.15625f);
  EXPECT_EQ(valueRamp(0.75f, kPositions, kValues, RampInterpolation::Smooth), 15.0f);
}

TEST(RampReference, ColorRampMixesEveryChannel) {
  const float positions[] = {0.0f, 1.0f};
  const glm::vec4 colors[] = {{1, 0, 0, 1}, {0, 0, 1, 0}};
  glm::vec4 c = colorRamp(0.25f, positions, colors, RampInterpolation::Linear);
  EXPECT_EQ(c, glm::vec4(0.75f, 0.0f, 0.25f, 0.75f));
}

TEST(RampReference, RejectsBadStopLists) {
  EXPECT_THROW(valueRamp(0.0f, {}, {}, RampInterpolation::Linear), InputError);
  EXPECT_THROW(valueRamp(0.0f, kPositions, std::span(kValues).first(3), RampInterpolation::Linear), InputError);
  std::vector<float> many(kRampMaxStops + 1, 0.0f);
  EXPECT_THROW(valueRamp(0.0f, many, many, RampInterpolation::Linear), InputError);
}

}  // namespace
}  // namespace openfab::gpu::reference
