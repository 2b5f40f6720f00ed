// Gallery samples measured against what they are meant to be: the
// aspherical microlens array (thesis §7.1, Fig. 7-5) has the analytic lens
// volume and baffle share, and the short tweezers (digital-material-design
// paper, test case 3) are hard around their control points and soft at
// the tips.
#include <gtest/gtest.h>

#include <cmath>

#include "core/world/world_file.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

// The lens height of Microlens.ofl at squared radius r2 (mm^2), with the
// sample's constants, computed here independently of the kernel.
double lensHeight(double r2) {
  const double pitch = 3.0, R = 2.0, k = -0.6, a4 = 0.005;
  auto sag = [&](double s) { return s / (R * (1 + std::sqrt(std::max(1 - (1 + k) * s / (R * R), 0.0)))) + a4 * s * s; };
  const double rim = 0.25 * pitch * pitch;
  return sag(rim) - sag(std::min(r2, rim));
}

TEST(Gallery, MicrolensArrayHasTheAnalyticLensVolumeAndBaffles) {
  const world::FabWorld w = world::loadFabWorld(kSamples + "/microlens-array.fab");
  const test::Rendered r = test::renderThreshold(w);
  const int clear = w.printer.slotOf(1), black = w.printer.slotOf(2);
  const double layer = w.printer.layerThicknessMm, voxel = testing::voxelVolumeMm3(w.printer);
  std::int64_t slabBlack = 0, slabAll = 0, lens = 0;
  for (const auto& [k, slots] : r.sink->layers()) {
    const bool inSlab = (k + 0.5) * layer < 2.0;
    for (std::uint8_t s : slots) {
      if (s != clear && s != black) continue;
      if (inSlab) {
        ++slabAll;
        slabBlack += s == black;
      } else {
        ++lens;
      }
    }
  }
  // Walls 0.3 mm thick around every 3 mm cell.
  EXPECT_NEAR(double(slabBlack) / double(slabAll), 1 - std::pow(2.7 / 3.0, 2), 0.02);
  // 100 lenslets, each the integral of its height over its cell.
  double cell = 0;
  const int n = 600;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n * 3.0 - 1.5, y = (j + 0.5) / n * 3.0 - 1.5;
      cell += lensHeight(x * x + y * y) * (3.0 / n) * (3.0 / n);
    }
  // Layers are not cut at the slab's top (2 mm), so the lenses' volume is
  // all of it less the slab's.
  EXPECT_NEAR((slabAll + lens) * voxel - 30.0 * 30.0 * 2.0, 100 * cell, 0.03 * 100 * cell);
  // The slices end at the lenses' apexes.
  EXPECT_NEAR(r.sink->info().layerCount * layer, 2.0 + lensHeight(0), layer);
}

TEST(Gallery, TweezersAreHardAroundTheirControlPointsAndSoftAtTheTips) {
  // Dithered as the sample says: the paper's level-1 2x2 tiles.
  const world::FabWorld w = world::loadFabWorld(kSamples + "/tweezers.fab");
  ASSERT_EQ(w.render.dither, "tiles");
  const auto sink = test::render(w, 2, "");
  const int soft = w.printer.slotOf(1), hard = w.printer.slotOf(2);
  const double side = 0.5;  // mm, the MIP-SL element
  std::vector<glm::dvec3> points;
  for (const auto& f : w.objects[0].graded->field.at("features"))
    points.push_back({f.at("at")[0].get<double>(), f.at("at")[1].get<double>(), f.at("at")[2].get<double>()});
  ASSERT_EQ(points.size(), 3u);
  const double tipsFrom = w.objects[0].transform[3].x + 27;  // the grip pads, 11 mm from the nearest point
  std::int64_t nearHard = 0, near = 0, tipHard = 0, tip = 0;
  for (const auto& [k, slots] : sink->layers())
    for (int j = 0; j < sink->info().height; ++j)
      for (int i = 0; i < sink->info().width; ++i) {
        const int col = i + sink->info().originVoxel[0], row = j + sink->info().originVoxel[1];
        const int s = sink->at(col, row, k);
        if (s != soft && s != hard) continue;
        const glm::dvec3 c((col + 0.5) * side, (row + 0.5) * side, (k + 0.5) * side);
        bool close = false;
        for (const auto& p : points) close |= glm::length(c - p) < 1.5;  // inside the 2 mm core
        if (close) {
          ++near;
          nearHard += s == hard;
        }
        if (c.x > tipsFrom) {
          ++tip;
          tipHard += s == hard;
        }
      }
  ASSERT_GT(near, 50);
  ASSERT_GT(tip, 50);
  EXPECT_GT(double(nearHard) / near, 0.95);
  EXPECT_EQ(tipHard, 0);
}

}  // namespace
}  // namespace openfab::fablet
