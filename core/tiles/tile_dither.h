#pragma once
// N-level tile dithering (paper §5): the element grid is cut into tiles of
// the library's pattern size (dummy elements fill the tiles at the border
// and outside the part, and are never printed); each tile's target modulus
// is the mean of its real elements, and it takes the pattern with the
// closest modulus, optionally after error diffusion over the tile grid:
//
//  - FloydSteinberg: the modulus error E' - E_chosen goes 7/16 right,
//    3/16 down-left, 5/16 down, 1/16 down-right, in raster order;
//  - Tensile (eq. 9-10): the compliance error 1/E' - 1/E_chosen of a tile
//    is handed whole to its right and its lower neighbour (and the next
//    tile layer, for 3D tiles); a tile adds the mean of what it received
//    to its own compliance, which keeps the elongation of each chain of
//    tiles under load right rather than the mean modulus. It rounds to the
//    pattern of closest compliance (the paper says closest modulus; see
//    docs/material-design.md for why that biases the result).
//  - TensileAlongLoad: our variant for a known load axis. Compliance error
//    flows only along the load (tiles in series add compliances) and
//    modulus error across it (tiles side by side add moduli). The paper's
//    rule also diffuses compliance sideways, which keeps the mean
//    compliance of each cross-section instead of its stiffness and so
//    over-stiffens mixed cross-sections.
//
// 2D libraries tile each layer on its own; 3D libraries tile the volume.
#include <cstdint>
#include <vector>

#include "core/tiles/tile_chooser.h"
#include "core/tiles/tile_library.h"

namespace openfab::tiles {

// Element grid with a target modulus per element; <= 0 marks elements
// outside the part. Element (x, y, z) is target[(z*ny + y)*nx + x].
struct ModulusGrid {
  int nx = 0, ny = 0, nz = 0;
  std::vector<double> target;
};

// Per element: 0 outside, 1 soft, 2 hard. `loadAxis` (0 x, 1 y, 2 z) is
// only used by TensileAlongLoad.
std::vector<std::uint8_t> ditherTiles(const ModulusGrid& grid, const std::vector<TilePattern>& library,
                                      TileDiffusion diffusion, int loadAxis = 1);

}  // namespace openfab::tiles
