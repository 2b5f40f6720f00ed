// The voxel FEA against closed forms: a bar in uniform tension stretches by
// FL/(EA), and bars in series add their compliances.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "core/common/error.h"
#include "core/fea/tensile_test.h"

namespace openfab::fea {
namespace {

constexpr double kEdge = 0.5e-3;  // the paper's 0.5 mm elements

TEST(TensileTest, HomogeneousBarMatchesFLOverEA) {
  ElasticGrid bar(10, 3, 2, kEdge, 2.0e6);
  bar.poisson = 0.3;
  TensileSetup setup;
  setup.force = 0.5;
  const TensileResult r = runTensileTest(bar, setup);
  const double L = 10 * kEdge, A = 3 * kEdge * 2 * kEdge;
  EXPECT_NEAR(r.elongation, 0.5 * L / (2.0e6 * A), 0.01 * 0.5 * L / (2.0e6 * A));
  EXPECT_NEAR(r.effectiveModulus, 2.0e6, 0.01 * 2.0e6);
  EXPECT_DOUBLE_EQ(r.loadedArea, A);
  EXPECT_TRUE(r.solve.converged);
}

TEST(TensileTest, PullAxisDoesNotChangeHomogeneousAnswer) {
  ElasticGrid cube(4, 4, 4, kEdge, 1.0e7);
  TensileSetup setup;
  double moduli[3];
  for (int axis = 0; axis < 3; ++axis) {
    setup.axis = axis;
    moduli[axis] = runTensileTest(cube, setup).effectiveModulus;
    EXPECT_NEAR(moduli[axis], 1.0e7, 1.0e5);
  }
}

TEST(TensileTest, TwoMaterialsInSeriesAddCompliances) {
  // Soft half then hard half along the pull axis; with nu = 0 the halves do
  // not constrain each other laterally, so the closed form is exact.
  const double soft = 7.79e5, hard = 2.31e8;
  ElasticGrid bar(12, 2, 2, kEdge);
  bar.poisson = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 12; ++i) bar.modulus[bar.element(i, j, k)] = i < 4 ? soft : hard;
  TensileSetup setup;
  setup.force = 2.0;
  const double A = 4 * kEdge * kEdge;
  const double expected = setup.force / A * (4 * kEdge / soft + 8 * kEdge / hard);
  EXPECT_NEAR(runTensileTest(bar, setup).elongation, expected, 0.01 * expected);
}

TEST(TensileTest, ClampedGripIsStifferThanRoller) {
  ElasticGrid bar(8, 2, 2, kEdge, 1.0e6);
  bar.poisson = 0.45;
  TensileSetup setup;
  const double roller = runTensileTest(bar, setup).elongation;
  setup.support = Support::Clamped;
  const double clamped = runTensileTest(bar, setup).elongation;
  EXPECT_LT(clamped, roller);
  EXPECT_GT(clamped, 0.85 * roller);  // the grip only matters near the end
}

TEST(TensileTest, VoidElementsCarryNoLoad) {
  // A bar with a missing column on one side behaves like the thinner bar.
  ElasticGrid bar(8, 3, 1, kEdge, 1.0e6);
  for (int i = 0; i < 8; ++i) bar.modulus[bar.element(i, 2, 0)] = 0;
  const TensileResult r = runTensileTest(bar, {});
  EXPECT_NEAR(r.loadedArea, 2 * kEdge * kEdge, 1e-15);
  EXPECT_NEAR(r.effectiveModulus, 1.0e6, 1.0e4);
}

TEST(TensileTest, EmptyLoadedFaceIsAnInputError) {
  ElasticGrid bar(4, 1, 1, kEdge, 1.0e6);
  bar.modulus[bar.element(3, 0, 0)] = 0;
  EXPECT_THROW(runTensileTest(bar, {}), InputError);
}

TEST(TensileTest, ResultIsIdenticalOnOneAndTwoThreads) {
  ElasticGrid bar(6, 40, 3, kEdge);
  for (std::size_t e = 0; e < bar.elementCount(); ++e) bar.modulus[e] = 1e6 * (1 + double(e % 7));
  TensileSetup setup;
  setup.axis = 1;
  double elongation[2];
  for (int t = 1; t <= 2; ++t)
    elongation[t - 1] = tbb::task_arena(t).execute([&] { return runTensileTest(bar, setup).elongation; });
  EXPECT_EQ(elongation[0], elongation[1]);
}

}  // namespace
}  // namespace openfab::fea
