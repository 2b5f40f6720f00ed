#include <algorithm>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "core/dither/error_diffusion_ditherer.h"
#include "mixture_fixtures.h"

namespace openfab::dither {
namespace {

using testing::Mixture;

class Diffusion : public ::testing::TestWithParam<DiffusionMode> {};

TEST_P(Diffusion, TotalsOfAGradedBallWithinHalfAPercent) {
  const testing::TestPrint ball = testing::gradedBall(40);
  ErrorDiffusionDitherer d(GetParam());
  const testing::Totals t = testing::totals(ball, testing::ditherPrint(d, ball, 5));
  for (const auto& [slot, target] : t.target)
    EXPECT_NEAR(t.achieved.at(slot), target, 0.005 * target) << "slot " << slot;
}

TEST_P(Diffusion, EachObjectKeepsItsOwnTotals) {
  // Two objects side by side: a 30/70 block and a 60/40 block of other
  // materials; the error of one must not leak into the other. (In Volume
  // mode the error the top layer sends up is lost, so the blocks must be
  // more than a few layers tall for 0.5 %; prints have hundreds.)
  testing::TestPrint p{32, 16, 64, 2, nullptr};
  p.mixture = [](int x, int, int) {
    return x < 16 ? Mixture{{1, 2}, {0.3f, 0.7f}} : Mixture{{3, 4}, {0.6f, 0.4f}};
  };
  ErrorDiffusionDitherer d(GetParam());
  const testing::Totals t = testing::totals(p, testing::ditherPrint(d, p, 4));
  for (const auto& [slot, target] : t.target) EXPECT_NEAR(t.achieved.at(slot), target, 0.005 * target);
}

TEST_P(Diffusion, SameOutputForAnyThreadCountAndSlabHeight) {
  const testing::TestPrint ball = testing::gradedBall(24);
  auto run = [&](int threads, int slab) {
    ErrorDiffusionDitherer d(GetParam());
    return tbb::task_arena(threads).execute([&] { return testing::ditherPrint(d, ball, slab); });
  };
  const auto reference = run(1, 1);
  EXPECT_EQ(run(2, 1), reference);
  EXPECT_EQ(run(2, 7), reference);
  EXPECT_EQ(run(1, 24), reference);
}

TEST_P(Diffusion, DenseAndSparseScansChooseAlike) {
  // The graded ball alone has three channels, a dense print (each row's
  // inputs gathered, then scanned); beside a box of three other materials,
  // past a gap of void, it has six, a sparse one (voxel by voxel). Void
  // keeps the box's error away, so the ball must come out the same.
  const testing::TestPrint ball = testing::gradedBall(24);
  testing::TestPrint wide = ball;
  wide.nx = ball.nx + 12;
  wide.mixture = [&](int x, int y, int z) {
    if (x < ball.nx) return ball.mixture(x, y, z);
    if (x < ball.nx + 4) return Mixture{};
    return Mixture{{4, 5, 6}, {0.2f, 0.3f + 0.01f * float(y), 0.5f}};
  };
  ErrorDiffusionDitherer dense(GetParam()), sparse(GetParam());
  const auto alone = testing::ditherPrint(dense, ball, 5);
  const auto beside = testing::ditherPrint(sparse, wide, 5);
  int differing = 0;
  for (int z = 0; z < ball.nz; ++z)
    for (int y = 0; y < ball.ny; ++y)
      for (int x = 0; x < ball.nx; ++x)
        differing += alone[(std::size_t(z) * ball.ny + y) * ball.nx + x] !=
                     beside[(std::size_t(z) * wide.ny + y) * wide.nx + x];
  EXPECT_EQ(differing, 0);
  EXPECT_NE(std::count(beside.begin(), beside.end(), 6), 0);
}

TEST_P(Diffusion, PlateOfManyMaterialsKeepsEveryTotal) {
  // Eight materials in six boxes, one or two per voxel: each voxel only
  // works on the channels that reached it, and no total may suffer.
  const testing::TestPrint plate = testing::partsPlate(60, 40, 48);
  ErrorDiffusionDitherer d(GetParam());
  const auto slots = testing::ditherPrint(d, plate, 5);
  const testing::Totals t = testing::totals(plate, slots);
  ASSERT_EQ(t.target.size(), 8u);
  for (const auto& [slot, target] : t.target) EXPECT_NEAR(t.achieved.at(slot), target, 0.005 * target) << "slot " << slot;
  for (int z = 0; z < plate.nz; ++z)
    for (int y = 0; y < plate.ny; ++y)
      for (int x = 0; x < plate.nx; ++x) {
        const Mixture m = plate.mixture(x, y, z);
        const auto s = slots[(std::size_t(z) * plate.ny + y) * plate.nx + x];
        if (m.slots.size() == 1) {
          ASSERT_EQ(s, m.slots[0]);  // single-material boxes stay exact
        }
      }
}

TEST_P(Diffusion, PlateIsTheSameForAnyThreadCountAndSlabHeight) {
  // Tall enough for many wavefront bands per layer and several layer pairs.
  const testing::TestPrint plate = testing::partsPlate(45, 70, 21);
  auto run = [&](int threads, int slab) {
    ErrorDiffusionDitherer d(GetParam());
    return tbb::task_arena(threads).execute([&] { return testing::ditherPrint(d, plate, slab); });
  };
  const auto reference = run(1, 21);
  EXPECT_EQ(run(2, 21), reference);
  EXPECT_EQ(run(2, 1), reference);
  EXPECT_EQ(run(2, 4), reference);
  EXPECT_EQ(run(1, 3), reference);
}

TEST_P(Diffusion, AMaterialAppearingInALaterSlabKeepsTheCarriedError) {
  // Slot 7 first appears in layer 9: slab by slab the error cells widen
  // mid-print, and the result must match dithering all layers at once.
  testing::TestPrint p{24, 20, 16, 3, nullptr};
  p.mixture = [](int x, int, int z) {
    if (z < 9) return Mixture{{2, 5}, {0.3f, 0.7f}};
    return Mixture{{2, 5, 7}, {0.3f, 0.5f, 0.2f + 0.01f * float(x)}};
  };
  auto run = [&](int slab) {
    ErrorDiffusionDitherer d(GetParam());
    return testing::ditherPrint(d, p, slab);
  };
  const auto whole = run(16);
  EXPECT_EQ(run(4), whole);
  EXPECT_EQ(run(1), whole);
  EXPECT_GT(testing::totals(p, whole).achieved.at(7), 0);
}

TEST_P(Diffusion, UniformMixtureIsSpreadEvenly) {
  // 25% of material 2 must be met in every 8x8 window, not gathered into
  // clumps or stripes.
  testing::TestPrint p{32, 32, 4, 2, nullptr};
  p.mixture = [](int, int, int) { return Mixture{{1, 2}, {0.75f, 0.25f}}; };
  ErrorDiffusionDitherer d(GetParam());
  const auto slots = testing::ditherPrint(d, p, 4);
  for (int z = 0; z < 4; ++z)
    for (int wy = 0; wy < 32; wy += 8)
      for (int wx = 0; wx < 32; wx += 8) {
        int hard = 0;
        for (int y = wy; y < wy + 8; ++y)
          for (int x = wx; x < wx + 8; ++x) hard += slots[(z * 32 + y) * 32 + x] == 2;
        EXPECT_GE(hard, 12);
        EXPECT_LE(hard, 20);
      }
}

INSTANTIATE_TEST_SUITE_P(Modes, Diffusion, ::testing::Values(DiffusionMode::Layer, DiffusionMode::Volume));

TEST(VolumeDiffusion, HoldsOneLayerOfErrorsHoweverTallThePrint) {
  testing::TestPrint p{30, 20, 96, 2, nullptr};
  p.mixture = [](int x, int, int z) { return Mixture{{1, 2}, {float(x) / 29, 1 - float(x) / 29}}; };
  ErrorDiffusionDitherer d(DiffusionMode::Volume);
  const SlabShape slab{30, 20, 8, 0};
  // The plane (and a flag per row), and for each of the two layers in
  // flight nine rows of cells and the gathered inputs of 16 rows (a share
  // per channel, a byte of channels, a byte of taps per voxel); a cell of
  // a two-material print is a float per channel, no mask.
  const std::size_t cell = 2 * sizeof(float);
  EXPECT_EQ(d.bytesFor(slab), (20 + 2 * 9) * 30 * cell + 20 + 2 * 16 * 30 * (cell + 2));
  for (int z0 = 0; z0 < p.nz; z0 += 8) {
    const engine::MixtureGrid grid = testing::slabGrid(p, z0, 8);
    std::vector<std::uint8_t> slots(grid.voxelCount());
    d.ditherSlab(grid, {30, 20, 8, z0}, slots);
    // The plane is nx*ny*channels floats, whatever the layer count so far.
    EXPECT_EQ(d.heldBytes(), 30 * 20 * cell + 20);
    EXPECT_LE(d.heldBytes(), d.bytesFor(slab));
  }
}

TEST(VolumeDiffusion, CarriesErrorAcrossLayers) {
  // A column of single voxels with 1/4 hard: in-layer diffusion has no
  // neighbour, so only the 3D kernel can reach the right total.
  testing::TestPrint p{1, 1, 40, 2, nullptr};
  p.mixture = [](int, int, int) { return Mixture{{1, 2}, {0.75f, 0.25f}}; };
  ErrorDiffusionDitherer layer(DiffusionMode::Layer), volume(DiffusionMode::Volume);
  const testing::Totals flat = testing::totals(p, testing::ditherPrint(layer, p, 3));
  const testing::Totals deep = testing::totals(p, testing::ditherPrint(volume, p, 3));
  EXPECT_EQ(flat.achieved.count(2), 0u);  // per layer, 0.25 always rounds to material 1
  EXPECT_EQ(deep.achieved.at(2), 10);
}

}  // namespace
}  // namespace openfab::dither
