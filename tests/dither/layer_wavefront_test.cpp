#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <vector>

#include "core/dither/layer_wavefront.h"

namespace openfab::dither {
namespace {

// Plays the schedule round by round: every band of a round must have its
// inputs complete before the round (bands of one round run at once), rows
// come in order without gaps, and no more than kLayersInFlight layers are
// started and unfinished.
void checkRounds(int layers, int rows, int band) {
  std::vector<int> done(layers, 0);
  int rounds = 0;
  while (done.back() < rows) {
    ASSERT_LT(++rounds, layers * rows + 2) << "no progress";
    const auto ready = readyBands(done, rows, band);
    ASSERT_FALSE(ready.empty());
    for (const WavefrontBand& b : ready) {
      EXPECT_EQ(b.y0, done[b.layer]);
      EXPECT_GT(b.y1, b.y0);
      EXPECT_LE(b.y1, std::min(b.y0 + band, rows));
      // Plane rows up to y1 - 1 are read: the layer below must be past row y1.
      if (b.layer > 0) {
        EXPECT_GE(done[b.layer - 1], std::min(b.y1 + 1, rows)) << "layer " << b.layer;
      }
      // The debt and buffers of layer z - kLayersInFlight pass to layer z.
      if (b.y0 == 0 && b.layer >= kLayersInFlight) {
        EXPECT_EQ(done[b.layer - kLayersInFlight], rows);
      }
    }
    for (const WavefrontBand& b : ready) done[b.layer] = b.y1;
    const int inFlight = int(std::count_if(done.begin(), done.end(), [&](int d) { return d > 0 && d < rows; }));
    EXPECT_LE(inFlight, kLayersInFlight);
  }
}

TEST(LayerWavefront, EveryRoundHasItsInputs) {
  checkRounds(7, 30, 4);
  checkRounds(5, 3, 8);  // bands taller than the layer
  checkRounds(1, 10, 3);
  checkRounds(6, 17, 1);
}

TEST(LayerWavefront, RunsTwoLayersAtOnce) {
  // Layer 1 starts two bands behind layer 0, not after it.
  const auto ready = readyBands({8, 0, 0}, 40, 4);
  ASSERT_EQ(ready.size(), 2u);
  EXPECT_EQ(ready[1].layer, 1);
  EXPECT_EQ(ready[1].y0, 0);
}

TEST(LayerWavefront, RunsEveryBandOnceAtAnyThreadCount) {
  for (int threads : {1, 2}) {
    std::vector<int> covered(5 * 30, 0);
    tbb::task_arena(threads).execute([&] {
      runLayerWavefront(5, 30, 4, [&](int z, int y0, int y1) {
        for (int y = y0; y < y1; ++y) ++covered[z * 30 + y];  // bands never overlap, so no race
      });
    });
    EXPECT_EQ(std::count(covered.begin(), covered.end(), 1), 150) << threads << " threads";
  }
}

}  // namespace
}  // namespace openfab::dither
