#include "core/gpu/reference/feature_field.h"

#include <cmath>

#include <gtest/gtest.h>

namespace openfab::gpu::reference {
namespace {

TEST(FeatureFieldReference, Distances) {
  EXPECT_FLOAT_EQ(distanceToPoint({3, 4, 0}, {0, 0, 0}), 5.0f);
  EXPECT_FLOAT_EQ(distanceToAxis({3, 4, 100}, {0, 0, -5}, {0, 0, 7}), 5.0f);
  EXPECT_FLOAT_EQ(distanceToPlane({1, 2, -3}, {0, 0, 1}, {0, 0, -2}), 4.0f);
  EXPECT_FLOAT_EQ(distanceToSegment({0, 2, 0}, {-1, 0, 0}, {1, 0, 0}), 2.0f);
  EXPECT_FLOAT_EQ(distanceToSegment({4, 4, 0}, {-1, 0, 0}, {1, 0, 0}), 5.0f);  // beyond an end
  EXPECT_FLOAT_EQ(distanceToSegment({0, 1, 0}, {2, 0, 0}, {2, 0, 0}), std::sqrt(5.0f));  // degenerate
}

TEST(FeatureFieldReference, TransitionsFallFromCoreToBoundaryEdge) {
  for (Transition t : {Transition::Linear, Transition::Exponential, Transition::Smoothstep}) {
    SCOPED_TRACE(int(t));
    EXPECT_EQ(featureTransition(0.5f, 1.0f, 2.0f, t), 1.0f);
    EXPECT_EQ(featureTransition(1.0f, 1.0f, 2.0f, t), 1.0f);
    EXPECT_EQ(featureTransition(3.0f, 1.0f, 2.0f, t), 0.0f);
    EXPECT_NEAR(featureTransition(2.9999f, 1.0f, 2.0f, t), 0.0f, 1e-3f);
    float previous = 1.0f;
    for (float d = 1.0f; d <= 3.0f; d += 0.05f) {
      float g = featureTransition(d, 1.0f, 2.0f, t);
      EXPECT_LE(g, previous);
      previous = g;
    }
  }
  EXPECT_FLOAT_EQ(featureTransition(2.0f, 1.0f, 2.0f, Transition::Linear), 0.5f);
  EXPECT_FLOAT_EQ(featureTransition(2.0f, 1.0f, 2.0f, Transition::Smoothstep), 0.5f);
  // Exponential falls faster than linear near the core.
  EXPECT_LT(featureTransition(1.5f, 1.0f, 2.0f, Transition::Exponential), 0.5f);
  // A zero boundary radius is a hard edge.
  EXPECT_EQ(featureTransition(1.0f, 1.0f, 0.0f, Transition::Linear), 1.0f);
  EXPECT_EQ(featureTransition(1.0001f, 1.0f, 0.0f, Transition::Linear), 0.0f);
}

TEST(FeatureFieldReference, CompositionIsTheRegulatedSum) {
  const Feature plane{FeatureKind::Plane, {0, 0, 0}, {0, 0, 1}, 0.0f, 2.0f, Transition::Linear};
  const Feature point{FeatureKind::Point, {0, 0, 1}, {}, 0.0f, 2.0f, Transition::Linear};
  const Feature both[] = {plane, point};
  // At z = 1: plane gives 0.5, point gives 1 -> clamped to 1.
  EXPECT_EQ(featureComposition(both, {0, 0, 1}), 1.0f);
  // At (0, 0, -1.5): plane 0.25, point (distance 2.5) 0.
  EXPECT_FLOAT_EQ(featureComposition(both, {0, 0, -1.5f}), 0.25f);
  EXPECT_EQ(featureComposition({}, {0, 0, 0}), 0.0f);
  const Feature axis{FeatureKind::Axis, {0, 0, 0}, {1, 0, 0}, 0.5f, 1.0f, Transition::Linear};
  const Feature segment{FeatureKind::Segment, {0, 0, 0}, {1, 0, 0}, 0.5f, 1.0f, Transition::Linear};
  EXPECT_EQ(featureInfluence(axis, {50, 0.5f, 0}), 1.0f);
  EXPECT_EQ(featureInfluence(segment, {50, 0.5f, 0}), 0.0f);
}

}  // namespace
}  // namespace openfab::gpu::reference
