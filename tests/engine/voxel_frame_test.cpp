// The exact-rational voxel-centre rule the voxelizer and the support map
// share, checked against 128-bit division.
#include <gtest/gtest.h>

#include <random>

#include "core/voxel/voxel_frame.h"

namespace openfab::voxel {
namespace {

// ceil((num / den - kHalfVoxel) / kSubdivisions) by exact division.
std::int64_t byDivision(Int128 num, Int128 den) {
  const Int128 a = num - kHalfVoxel * den, b = kSubdivisions * den;
  const Int128 q = a / b;
  return static_cast<std::int64_t>(q * b < a ? q + 1 : q);  // C++ truncates toward zero
}

TEST(VoxelFrame, TheCentreAboveARationalPointIsExact) {
  std::mt19937_64 rng(7);
  // Edge functions of fixed-point triangles reach about 2^50; hit points
  // lie within a few thousand voxels of the origin.
  std::uniform_int_distribution<std::int64_t> dens(1, std::int64_t(1) << 50), cells(-5000, 5000),
      offsets(-3, 3);
  for (int i = 0; i < 200000; ++i) {
    const Int128 den = dens(rng);
    // Points exactly on a centre, one unit either side of it, and anywhere.
    const Int128 centre = (Int128(cells(rng)) * kSubdivisions + kHalfVoxel) * den;
    for (const Int128 num : {centre, centre + offsets(rng), centre - 1, centre + 1,
                             Int128(cells(rng)) * kSubdivisions * den + Int128(dens(rng))}) {
      ASSERT_EQ(firstCentreAtOrAbove(num, den), byDivision(num, den)) << i;
    }
  }
  // A point on a centre belongs to that voxel; a hair below it too.
  EXPECT_EQ(firstCentreAtOrAbove(Int128(kHalfVoxel) * 3, 3), 0);
  EXPECT_EQ(firstCentreAtOrAbove(Int128(kHalfVoxel) * 3 + 1, 3), 1);
  EXPECT_EQ(firstCentreAtOrAbove(Int128(kHalfVoxel) * 3 - 1, 3), 0);
  EXPECT_EQ(firstCentreAtOrAbove(-Int128(kHalfVoxel), 1), -1);
}

}  // namespace
}  // namespace openfab::voxel
