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
// Largest voxel index whose centre is <= a fixed-point coordinate.
inline std::int64_t lastCentreAtOrBelow(std::int64_t fixed) {
  const std::int64_t a = fixed - kHalfVoxel;
  return a >= 0 ? a / kSubdivisions : -((-a + kSubdivisions - 1) / kSubdivisions);
}

}  // namespace openfab::voxel
