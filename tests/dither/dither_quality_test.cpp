#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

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

// The report sums runs of one mixture at once (one material alone, or two
// in the same order); voxel by voxel, from the shares the grid holds, it
// must come to the same. A print with every kind of run, broken within
// windows and rows that are not a whole number of windows, and slots that
// are void or outside the voxel's mixture.
TEST(DitherQuality, RunsAddUpAsVoxelByVoxel) {
  testing::TestPrint p{29, 11, 19, 3, nullptr};
  p.mixture = [](int x, int y, int z) -> Mixture {
    const float f = 0.05f + 0.9f * float((x * 7 + y * 3 + z * 5) % 17) / 16.0f;
    if (x == 15 || (x + y + z) % 23 == 0) return {};
    if (x < 5 || (x > 24 && y % 3 == 0)) return {{std::uint8_t(1 + z % 2)}, {1.0f}};
    if (x < 13) return {{2, 3}, {f, 1 - f}};
    if (x < 15) return {{3, 2}, {f, 1 - f}};
    return {{1, 2, 3}, {f, 0.5f, 1 - f}};
  };
  std::vector<std::uint8_t> slots(std::size_t(p.nx) * p.ny * p.nz);
  for (std::size_t v = 0; v < slots.size(); ++v) {
    const std::uint32_t h = std::uint32_t(v) * 2654435761u;
    slots[v] = (h >> 28) < 11 ? std::uint8_t(2 + (h >> 27) % 2) : std::uint8_t((h >> 24) % 4);
  }
  const int slabLayers = 5;
  DitherQuality q;
  // Voxel by voxel: target and achieved per slot, and per 8x8 window of a
  // layer and 8x8x8 window of a band, as (window, slot) -> sums.
  std::map<int, double> target, achieved;
  std::map<std::tuple<int, int, int>, int> count2d, count3d;
  std::map<std::tuple<int, int, int, int>, double> target2d, achieved2d, target3d, achieved3d;
  std::size_t voxels = 0;
  const std::size_t layer = std::size_t(p.nx) * p.ny;
  for (int z0 = 0; z0 < p.nz; z0 += slabLayers) {
    const int layers = std::min(slabLayers, p.nz - z0);
    const engine::MixtureGrid grid = testing::slabGrid(p, z0, layers);
    const std::span<const std::uint8_t> slab(slots.data() + z0 * layer, layers * layer);
    q.addSlab(grid, {p.nx, p.ny, layers, z0}, slab);
    for (std::size_t v = 0; v < grid.voxelCount(); ++v) {
      if (grid.size(int(v)) == 0) continue;
      const int x = int(v % p.nx), y = int(v / p.nx % p.ny), z = z0 + int(v / layer);
      ++voxels;
      ++count2d[{x / 8, y / 8, z}], ++count3d[{x / 8, y / 8, z / 8}];
      const engine::Shares shares = grid.quantities(v);
      for (std::size_t i = 0; i < shares.size(); ++i) {
        const int slot = grid.materials(v)[i];
        target[slot] += shares[i];
        target2d[{x / 8, y / 8, z, slot}] += shares[i], target3d[{x / 8, y / 8, z / 8, slot}] += shares[i];
      }
      if (slab[v]) {
        achieved[slab[v]] += 1;
        achieved2d[{x / 8, y / 8, z, slab[v]}] += 1, achieved3d[{x / 8, y / 8, z / 8, slab[v]}] += 1;
      }
    }
  }
  q.finish();
  const auto localError = [](const auto& count, const auto& target, const auto& achieved, int slot) {
    double sum = 0;
    for (const auto& [w, n] : count) {
      const auto key = std::tuple_cat(w, std::make_tuple(slot));
      const auto t = target.find(key), a = achieved.find(key);
      sum += std::abs((t == target.end() ? 0.0 : t->second) - (a == achieved.end() ? 0.0 : a->second)) / n;
    }
    return sum / count.size();
  };
  const auto materials = q.materials();
  ASSERT_EQ(materials.size(), 3u);
  EXPECT_EQ(q.toJson()["voxels"], voxels);
  for (const DitherQuality::Material& m : materials) {
    SCOPED_TRACE(int(m.slot));
    EXPECT_NEAR(m.targetFraction, target[m.slot] / voxels, 1e-12);
    EXPECT_NEAR(m.achievedFraction, achieved[m.slot] / voxels, 1e-12);
    EXPECT_NEAR(m.localError2d, localError(count2d, target2d, achieved2d, m.slot), 1e-9);
    EXPECT_NEAR(m.localError3d, localError(count3d, target3d, achieved3d, m.slot), 1e-9);
  }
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
