#pragma once
// The printer's voxel lattice. Voxel (i, j, k) of the build volume spans
// [i, i+1) x [j, j+1) x [k, k+1) voxel units from the build volume's corner,
// with its centre at (i+0.5, j+0.5, k+0.5). Every object of every print is
// voxelized on this same lattice, which is what makes parts that share a
// face meet without gap or overlap.
//
// Geometry is snapped to fixed point with kSubdivisions steps per voxel, so
// all voxelization decisions are exact integer arithmetic (see
// parity_voxelizer.h).
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

namespace openfab::voxel {

inline constexpr int kSubdivisionBits = 8;
inline constexpr std::int64_t kSubdivisions = 1 << kSubdivisionBits;  // per voxel
inline constexpr std::int64_t kHalfVoxel = kSubdivisions / 2;

struct VoxelFrame {
  glm::dvec3 voxelSizeMm{0.1, 0.1, 0.1};

  // Fixed-point coordinate of a position in mm along an axis.
  std::int64_t toFixed(double mm, int axis) const {
    return std::llround(mm / voxelSizeMm[axis] * double(kSubdivisions));
  }
  // Centre of voxel index i along an axis, in fixed point.
  static std::int64_t centreFixed(std::int64_t i) { return i * kSubdivisions + kHalfVoxel; }
  // Centre of voxel index i along an axis, in mm.
  double centreMm(std::int64_t i, int axis) const { return (double(i) + 0.5) * voxelSizeMm[axis]; }
};

// Smallest voxel index whose centre is >= a fixed-point coordinate.
inline std::int64_t firstCentreAtOrAbove(std::int64_t fixed) {
  const std::int64_t a = fixed - kHalfVoxel;
  return a >= 0 ? (a + kSubdivisions - 1) / kSubdivisions : -((-a) / kSubdivisions);
}
// Exact products of fixed-point coordinates (edge functions times
// coordinates) need 128 bits.
__extension__ typedef __int128 Int128;

// Smallest voxel index whose centre is >= the exact rational coordinate
// num / den (fixed point, den > 0): ceil((num / den - kHalfVoxel) /
// kSubdivisions). A double quotient estimates it and exact 128-bit
// products correct it: a 128-bit division costs ~100 cycles, and this runs
// for every voxel column under a triangle.
inline std::int64_t firstCentreAtOrAbove(Int128 num, Int128 den) {
  const Int128 a = num - kHalfVoxel * den, b = kSubdivisions * den;
  auto q = static_cast<std::int64_t>(std::ceil(double(a) / double(b)));
  while (Int128(q) * b < a) ++q;
  while (Int128(q - 1) * b >= a) --q;
  return q;
}
// Largest voxel index whose centre is <= a fixed-point coordinate.
inline std::int64_t lastCentreAtOrBelow(std::int64_t fixed) {
  const std::int64_t a = fixed - kHalfVoxel;
  return a >= 0 ? a / kSubdivisions : -((-a + kSubdivisions - 1) / kSubdivisions);
}

}  // namespace openfab::voxel
