// The memory budget holds however tall the print is.
#include <gtest/gtest.h>

#include "core/material/standard_stages.h"
#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

// A sink that only counts, so the test measures the engine alone.
class CountingSink final : public output::SliceSink {
 public:
  void begin(const output::PrintInfo&) override {}
  void consume(std::span<const output::Slice> slices) override {
    ++slabs;
    layers += static_cast<int>(slices.size());
  }
  void finish(const output::RenderStats&) override {}
  int slabs = 0;
  int layers = 0;
};

std::size_t peakFor(double heightMm, std::size_t budget, CountingSink& sink) {
  auto w = testing::emptyWorld(300, 25.4 / 300, {120, 120, 320});
  // A 40 x 40 mm column: 472 x 472 voxels per layer at 300 DPI.
  testing::addObject(w, "column", testing::boxMesh({40, 40, 0}, {80, 80, heightMm}), 1);
  engine::RenderOptions options;
  options.memoryBudgetBytes = budget;
  MemoryLedger ledger;
  engine::render(w, options, sink, &ledger);
  return ledger.peak();
}

TEST(MemoryBudget, TwelveInchPrintStaysWithinBudget) {
  const std::size_t budget = std::size_t(64) << 20;
  CountingSink sink;
  const std::size_t peak = peakFor(12 * 25.4, budget, sink);
  EXPECT_EQ(sink.layers, 3600);
  EXPECT_GT(sink.slabs, 10);  // it streamed
  EXPECT_LE(peak, budget + (std::size_t(150) << 20));
}

TEST(MemoryBudget, PeakDoesNotGrowWithHeight) {
  const std::size_t budget = std::size_t(64) << 20;
  CountingSink a, b;
  const std::size_t three = peakFor(3 * 25.4, budget, a);
  const std::size_t twelve = peakFor(12 * 25.4, budget, b);
  EXPECT_NEAR(double(twelve), double(three), 0.1 * double(three));
}

TEST(MemoryBudget, ThreeDimensionalDiffusionOfAOneInchSphereAt600By300Dpi) {
  // Where a peer tool's 3D mode runs out of 24 GB: a 1-inch ball graded
  // bottom to top at PolyJet resolution (600 x 300 DPI, 32 um layers,
  // 146 million voxels in its box). The diffuser holds one error plane, so
  // the engine stays within its budget, and each material's total stays
  // within 0.5 % of its target.
  auto w = testing::emptyWorld(600, 0.032, {60, 60, 40});
  w.printer.dpiY = 300;
  world::Object ball;
  ball.name = "ball";
  ball.shape = w.addShape("ball", testing::sphereMesh({30, 30, 12.7}, 12.7, 96));
  ball.graded = world::GradedBinding{1, 2, {{"soft", 7.79e5}, {"hard", 2.31e8}, {"features", {{{"type", "plane"}, {"point", {30, 30, 25.4}},
                                                           {"normal", {0, 0, 1}}, {"boundaryRadius", 25.4}}}}}};
  w.addObject(ball);
  w.render.support = false;
  engine::RenderOptions options;
  options.dither = "error-diffusion-3d";
  options.memoryBudgetBytes = std::size_t(256) << 20;
  options.stages = material::makeStandardStage;
  CountingSink sink;
  MemoryLedger ledger;
  const output::RenderStats stats = engine::render(w, options, sink, &ledger);
  EXPECT_EQ(sink.layers, 794);
  EXPECT_LE(ledger.peak(), options.memoryBudgetBytes);
  for (const auto& m : stats.ditherQuality.at("materials")) {
    const double target = m.at("target"), achieved = m.at("achieved");
    EXPECT_NEAR(achieved, target, 0.005 * target) << m.dump();
  }
}

TEST(MemoryBudget, BudgetTooSmallForOneLayerIsAnInputError) {
  CountingSink sink;
  EXPECT_THROW(peakFor(10, 1 << 16, sink), InputError);
}

}  // namespace
}  // namespace openfab
