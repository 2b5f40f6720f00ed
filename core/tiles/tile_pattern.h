#pragma once
// A tile pattern (paper §4): a k x k (2D, one layer) or k x k x k (3D)
// block of elements, each soft (0) or hard (1), and the effective Young's
// modulus the FEA gives a bar made of it. Cell (x, y, z) is
// cells[(z*side + y)*side + x]; z is 0 for 2D patterns.
#include <cstdint>
#include <vector>

namespace openfab::tiles {

struct TilePattern {
  int dimension = 2;   // 2 or 3
  int side = 1;        // elements per edge
  int level = 0;       // N of the N-level library it was built at
  std::vector<std::uint8_t> cells;
  double modulus = 0;  // Pa, from the virtual tensile test

  int depth() const { return dimension == 3 ? side : 1; }
  std::size_t cellCount() const { return std::size_t(side) * side * depth(); }
  std::uint8_t at(int x, int y, int z) const { return cells[(std::size_t(z) * side + y) * side + x]; }
  double hardFraction() const;
};

// Level-0 candidates of side k: the isotropic patterns, i.e. every union of
// orbits of the square's (2D) or cube's (3D) symmetry group (8 for a 2D 3x3
// tile, 16 for a 3D 3x3x3 one, as in the paper's Fig. 7 and 8). For k = 2
// the group has a single orbit, so, like the paper's Fig. 6, the 2x2(x2)
// patterns fill 0..k^d cells in Bayer order instead, spreading the hard
// cells as evenly as the tile allows.
std::vector<TilePattern> levelZeroCandidates(int dimension, int side);

// Level N from N-1 (paper Fig. 9): the cells of `basis` (a level-0 layout)
// are replaced by the `soft` pattern where soft and by `hard` where hard.
TilePattern compose(const TilePattern& basis, const TilePattern& soft, const TilePattern& hard);

}  // namespace openfab::tiles
