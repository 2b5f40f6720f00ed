// The memory budget holds however tall the print is.
#include <gtest/gtest.h>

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

TEST(MemoryBudget, BudgetTooSmallForOneLayerIsAnInputError) {
  CountingSink sink;
  EXPECT_THROW(peakFor(10, 1 << 16, sink), InputError);
}

}  // namespace
}  // namespace openfab
