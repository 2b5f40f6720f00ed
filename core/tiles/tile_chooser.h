#pragma once
// Pattern choice for one layer of tiles at a time (paper §5), in printer
// order, so the same code serves a whole element grid (the tensile-bar
// evaluation) and the engine's slab-by-slab dither stage. A chooser keeps
// only what the tensile rule hands from one tile layer to the next (3D
// tiles): two numbers per tile of a layer, never the print.
#include <cstdint>
#include <span>
#include <vector>

#include "core/tiles/tile_pattern.h"

namespace openfab::tiles {

// In the order of world::TileDitherSettings::kDiffusions ("closest", ...).
enum class TileDiffusion { None, FloydSteinberg, Tensile, TensileAlongLoad };

class TileChooser {
 public:
  // `library` sorted by modulus (a monotone library level). `loadAxis`
  // (0 x, 1 y, 2 z) is only used by TensileAlongLoad. Tiles of a layer are
  // t = j * tilesX + i.
  TileChooser(const std::vector<TilePattern>& library, TileDiffusion diffusion, int loadAxis, int tilesX,
              int tilesY);

  // Chooses a pattern for every tile of the next tile layer. `target` is
  // the mean modulus of each tile's real elements, <= 0 for a tile with
  // none (its choice is left 0). 3D tiles receive the tensile error of the
  // layer chosen before, 2D tiles only errors from within their layer.
  void chooseLayer(std::span<const double> target, std::span<std::uint32_t> choice);

  // Forgets the layer below (the next layer starts a new chain).
  void restart() { belowValid_ = false; }

  std::size_t bytes() const;
  static std::size_t bytesFor(int tilesX, int tilesY);

 private:
  void chooseFloydSteinberg(std::span<const double> target, std::span<std::uint32_t> choice);
  void chooseTensile(std::span<const double> target, std::span<std::uint32_t> choice, int loadAxis);
  std::size_t index(int i, int j) const { return std::size_t(j) * tx_ + i; }

  const std::vector<TilePattern>& lib_;
  TileDiffusion diffusion_;
  int loadAxis_;
  int tx_, ty_;
  bool acrossLayers_;
  // Floyd-Steinberg: the targets plus the error received so far.
  std::vector<double> adjusted_;
  // Tensile: what each tile hands on (compliance 1/E' - 1/E_chosen, and
  // modulus E' - E_chosen), for this layer and the one below.
  std::vector<double> sentCompliance_, sentModulus_, belowCompliance_, belowModulus_;
  std::vector<std::uint8_t> real_, belowReal_;
  bool belowValid_ = false;
};

// Index of the pattern whose modulus is closest to `modulus` (library
// sorted by modulus).
std::size_t closestPattern(const std::vector<TilePattern>& library, double modulus);

}  // namespace openfab::tiles
