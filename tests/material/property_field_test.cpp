#include <gtest/gtest.h>

#include <cmath>

#include "core/material/property_field.h"

namespace openfab::material {
namespace {

ControlFeature feature(ControlFeature::Kind kind, glm::dvec3 origin, glm::dvec3 vector,
                       Transition t = Transition::linear()) {
  ControlFeature f;
  f.kind = kind;
  f.origin = origin;
  f.vector = vector;
  f.coreRadius = 1;
  f.boundaryRadius = 2;
  f.transition = t;
  return f;
}

TEST(ControlFeature, DistancesFollowTheFeatureShape) {
  using K = ControlFeature::Kind;
  const glm::dvec3 p(3, 4, 5);
  EXPECT_DOUBLE_EQ(feature(K::Point, {0, 0, 0}, {}).distance(p), std::sqrt(50.0));
  EXPECT_DOUBLE_EQ(feature(K::Axis, {0, 0, 0}, {0, 0, 2}).distance(p), 5);
  EXPECT_DOUBLE_EQ(feature(K::Plane, {0, 0, 1}, {0, 0, -3}).distance(p), 4);
  // Beyond the segment's end the distance is to the end point.
  EXPECT_DOUBLE_EQ(feature(K::Segment, {0, 0, 0}, {0, 0, 2}).distance(p), std::sqrt(9 + 16 + 9.0));
  EXPECT_DOUBLE_EQ(feature(K::Segment, {0, 0, 0}, {0, 0, 10}).distance(p), 5);
}

TEST(ControlFeature, CoreIsHardBoundaryFallsOffOutsideIsSoft) {
  const ControlFeature f = feature(ControlFeature::Kind::Plane, {0, 0, 0}, {1, 0, 0});
  EXPECT_EQ(f.influence({0.5, 0, 0}), 1);
  EXPECT_DOUBLE_EQ(f.influence({2, 0, 0}), 0.5);  // halfway through the boundary
  EXPECT_EQ(f.influence({3.5, 0, 0}), 0);
}

TEST(Transition, ShapesStartAtOneAndEndAtZero) {
  for (const Transition& t : {Transition::linear(), Transition::smoothstep(), Transition::exponential(4),
                              Transition::curve({{0, 1}, {0.2, 0.9}, {1, 0}})}) {
    EXPECT_NEAR(t(0), 1, 1e-12);
    EXPECT_NEAR(t(1), 0, 1e-12);
    for (double x = 0.05; x < 1; x += 0.05) EXPECT_GE(t(x - 0.05), t(x));  // monotone
  }
  EXPECT_DOUBLE_EQ(Transition::smoothstep()(0.5), 0.5);
  EXPECT_LT(Transition::exponential(4)(0.5), 0.5);  // falls fast near the core
  EXPECT_DOUBLE_EQ(Transition::curve({{0, 1}, {0.2, 0.9}, {1, 0}})(0.1), 0.95);
}

TEST(PropertyField, RegulatedSumClampsOverlappingFeatures) {
  PropertyField field;
  field.soft = 1e6;
  field.hard = 1e8;
  EXPECT_EQ(field.value({0, 0, 0}), 1e6);  // no features: soft everywhere
  field.features.push_back(feature(ControlFeature::Kind::Point, {0, 0, 0}, {}));
  field.features.push_back(feature(ControlFeature::Kind::Point, {4, 0, 0}, {}));
  // Each point asks for 0.5 at x = 2: the shares add.
  EXPECT_DOUBLE_EQ(field.hardShare({2, 0, 0}), 1.0);
  // Inside both cores the sum is 2, clamped to 1 by h.
  field.features[1].origin = {0.5, 0, 0};
  EXPECT_DOUBLE_EQ(field.hardShare({0.25, 0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(field.value({0.25, 0, 0}), 1e8);
}

TEST(PropertyField, SampleMatchesPointwiseValues) {
  PropertyField field;
  field.soft = 1;
  field.hard = 3;
  field.features.push_back(feature(ControlFeature::Kind::Axis, {0, 0, 0}, {0, 1, 0}, Transition::smoothstep()));
  SampleGrid grid{{-2, 0, -2}, {0.5, 1, 0.5}, 9, 2, 9};
  std::vector<double> out(grid.count());
  field.sample(grid, out);
  for (int k = 0; k < 9; ++k)
    for (int i = 0; i < 9; ++i)
      EXPECT_DOUBLE_EQ(out[(k * 2 + 1) * 9 + i], field.value({-2 + 0.5 * i, 1, -2 + 0.5 * k}));
}

}  // namespace
}  // namespace openfab::material
