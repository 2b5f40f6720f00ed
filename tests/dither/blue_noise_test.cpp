#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/dither/blue_noise_ditherer.h"
#include "mixture_fixtures.h"

namespace openfab::dither {
namespace {

using testing::Mixture;

TEST(BlueNoiseMask, IsADeterministicPermutation) {
  const BlueNoiseMask a = BlueNoiseMask::generate(8), b = BlueNoiseMask::generate(8);
  EXPECT_EQ(a.ranks(), b.ranks());
  std::vector<std::uint32_t> sorted = a.ranks();
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
}

TEST(BlueNoiseMask, FirstRanksAreSpreadOut) {
  // Blue noise: the 8 lowest-ranked cells of a 8^3 mask (one per 64 cells)
  // keep well apart on the torus, unlike clumped white noise.
  const BlueNoiseMask m = BlueNoiseMask::generate(8);
  std::vector<std::array<int, 3>> cells;
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        if (m.rank(x, y, z) < 8) cells.push_back({x, y, z});
  auto wrap = [](int d) { d = std::abs(d) % 8; return std::min(d, 8 - d); };
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::size_t j = i + 1; j < cells.size(); ++j) {
      const int dx = wrap(cells[i][0] - cells[j][0]), dy = wrap(cells[i][1] - cells[j][1]),
                dz = wrap(cells[i][2] - cells[j][2]);
      EXPECT_GE(dx * dx + dy * dy + dz * dz, 8);
    }
}

TEST(BlueNoiseMask, CacheFileRoundTripsAndRejectsDamage) {
  const auto dir = std::filesystem::temp_directory_path() / "openfab-blue-noise-test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "mask.bin";
  const BlueNoiseMask m = BlueNoiseMask::generate(8);
  m.write(file);
  auto back = BlueNoiseMask::read(file, 8);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->ranks(), m.ranks());
  EXPECT_FALSE(BlueNoiseMask::read(file, 16).has_value());  // other size
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(20);
    f.put('\x7f');
  }
  EXPECT_FALSE(BlueNoiseMask::read(file, 8).has_value());
  std::filesystem::remove_all(dir);
}

TEST(BlueNoiseDitherer, UniformMixtureHitsItsShareExactlyPerMaskPeriod) {
  const BlueNoiseMask mask = BlueNoiseMask::generate(8);
  testing::TestPrint p{8, 8, 8, 3, nullptr};
  p.mixture = [](int, int, int) { return Mixture{{4, 2, 9}, {0.25f, 0.5f, 0.25f}}; };
  BlueNoiseDitherer d(mask);
  const testing::Totals t = testing::totals(p, testing::ditherPrint(d, p, 3));
  // Thresholds are (rank + 0.5)/512, so each share is met to the voxel.
  EXPECT_EQ(t.achieved.at(2), 256);
  EXPECT_EQ(t.achieved.at(4), 128);
  EXPECT_EQ(t.achieved.at(9), 128);
}

TEST(BlueNoiseDitherer, SameOutputForAnyThreadCountAndSlabHeight) {
  const BlueNoiseMask mask = BlueNoiseMask::generate(8);
  const testing::TestPrint ball = testing::gradedBall(20);
  BlueNoiseDitherer d(mask);
  const auto reference = tbb::task_arena(1).execute([&] { return testing::ditherPrint(d, ball, 20); });
  EXPECT_EQ(tbb::task_arena(2).execute([&] { return testing::ditherPrint(d, ball, 3); }), reference);
  const testing::Totals t = testing::totals(ball, reference);
  for (const auto& [slot, target] : t.target) EXPECT_NEAR(t.achieved.at(slot), target, 0.02 * target + 3);
}

}  // namespace
}  // namespace openfab::dither
