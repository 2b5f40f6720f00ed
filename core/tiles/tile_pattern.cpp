#include "core/tiles/tile_pattern.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <stdexcept>

namespace openfab::tiles {
namespace {

// The symmetries of the square (8) or cube (48): axis permutations with
// optional mirror per axis.
std::vector<std::array<int, 3>> symmetricImages(int dimension, int side, int x, int y, int z) {
  std::vector<std::array<int, 3>> out;
  std::array<int, 3> perm = {0, 1, 2};
  const int axes = dimension;
  do {
    if (axes == 2 && perm[2] != 2) continue;
    for (int flips = 0; flips < (1 << axes); ++flips) {
      const int p[3] = {x, y, z};
      std::array<int, 3> q = {0, 0, 0};
      for (int a = 0; a < axes; ++a) {
        const int v = p[perm[a]];
        q[a] = (flips >> a & 1) ? side - 1 - v : v;
      }
      out.push_back(q);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

// Fill order of a 2x2 tile [0 2; 3 1] and its 3D analogue: each next cell
// is as far as possible from those already hard.
constexpr int kBayer2d[4] = {0, 2, 3, 1};
// 3D: the four even-parity cells first (half = the 3D checkerboard).
constexpr int kBayer3d[8] = {0, 7, 6, 1, 5, 2, 3, 4};  // rank of cell x + 2y + 4z

}  // namespace

double TilePattern::hardFraction() const {
  return double(std::count(cells.begin(), cells.end(), 1)) / double(cells.size());
}

std::vector<TilePattern> levelZeroCandidates(int dimension, int side) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("tile dimension must be 2 or 3");
  if (side < 1) throw std::invalid_argument("tile side must be >= 1");
  TilePattern base;
  base.dimension = dimension;
  base.side = side;
  base.cells.assign(base.cellCount(), 0);
  std::vector<TilePattern> out;
  if (side == 2) {
    const int* rank = dimension == 2 ? kBayer2d : kBayer3d;
    for (std::size_t hard = 0; hard <= base.cellCount(); ++hard) {
      TilePattern p = base;
      for (std::size_t c = 0; c < p.cellCount(); ++c) p.cells[c] = std::size_t(rank[c]) < hard;
      out.push_back(p);
    }
    return out;
  }
  // Orbits under the symmetry group, numbered by first cell.
  std::vector<int> orbit(base.cellCount(), -1);
  int orbits = 0;
  for (int z = 0; z < base.depth(); ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) {
        const std::size_t c = (std::size_t(z) * side + y) * side + x;
        if (orbit[c] >= 0) continue;
        for (const auto& q : symmetricImages(dimension, side, x, y, z))
          orbit[(std::size_t(q[2]) * side + q[1]) * side + q[0]] = orbits;
        ++orbits;
      }
  if (orbits > 20) throw std::invalid_argument("tile side too large for exhaustive isotropic patterns");
  for (int set = 0; set < (1 << orbits); ++set) {
    TilePattern p = base;
    for (std::size_t c = 0; c < p.cellCount(); ++c) p.cells[c] = (set >> orbit[c]) & 1;
    out.push_back(p);
  }
  return out;
}

TilePattern compose(const TilePattern& basis, const TilePattern& soft, const TilePattern& hard) {
  if (soft.side != hard.side || soft.dimension != hard.dimension || basis.dimension != soft.dimension)
    throw std::invalid_argument("compose: patterns of different shapes");
  TilePattern out;
  out.dimension = basis.dimension;
  out.side = basis.side * soft.side;
  out.level = std::max(soft.level, hard.level) + 1;
  out.cells.assign(out.cellCount(), 0);
  const int s = soft.side;
  for (int z = 0; z < out.depth(); ++z)
    for (int y = 0; y < out.side; ++y)
      for (int x = 0; x < out.side; ++x) {
        const int bz = out.dimension == 3 ? z / s : 0, iz = out.dimension == 3 ? z % s : 0;
        const TilePattern& src = basis.at(x / s, y / s, bz) ? hard : soft;
        out.cells[(std::size_t(z) * out.side + y) * out.side + x] = src.at(x % s, y % s, iz);
      }
  return out;
}

}  // namespace openfab::tiles
