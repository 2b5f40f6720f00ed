#pragma once
// Tile dithering as a dither stage (digital material design paper §5): the
// voxels graded between a soft and a hard material are cut into tiles of a
// tile library's pattern size, each tile's target modulus is the mean of
// its voxels' moduli, and it is printed as the library pattern the chosen
// diffusion picks (see tiles/tile_chooser.h). Stiffness, not the volume
// fraction, is what the patterns match: a tile's hard fraction follows the
// FEA modulus curve, so the quality report's achieved fractions differ
// from the targets by design.
//
// A voxel's modulus follows from its mixture the way a property field
// defines it (paper §3): E = E_soft + f (E_hard - E_soft) for the hard
// share f, with the library's E_soft and E_hard. Voxels of other materials
// are not tiled (threshold: their largest share); void voxels and those
// other voxels are the paper's dummy elements. A voxel whose mixture holds
// only one of the pair keeps that material whatever its tile's pattern
// says, so an object of the hard material next to a graded one stays hard.
//
// Tiles start at the slab's first column and row; 3D tiles start at global
// layers that are multiples of their depth, which the engine aligns slabs
// to (layerMultiple), so the output does not depend on the slab split.
#include <optional>

#include "core/dither/ditherer.h"
#include "core/tiles/tile_chooser.h"
#include "core/world/fab_world.h"

namespace openfab::dither {

struct TileDitherSpec {
  std::vector<tiles::TilePattern> patterns;  // one monotone library level, soft to hard
  double softModulus = 0, hardModulus = 0;   // Pa, of the library
  engine::MaterialSlot softSlot = 0, hardSlot = 0;
  tiles::TileDiffusion diffusion = tiles::TileDiffusion::Tensile;
  int loadAxis = -1;

  // Reads the world's render.tiles and its library file; errors name the
  // file and field.
  static TileDitherSpec fromWorld(const world::FabWorld& world);
};

class TileDitherer final : public Ditherer {
 public:
  explicit TileDitherer(TileDitherSpec spec);
  std::string name() const override { return "tiles"; }
  int layerMultiple() const override { return depth_; }
  void ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                  std::span<std::uint8_t> slots) override;
  std::size_t bytesFor(const SlabShape& shape) const override;

 private:
  // Dithers the slab's layers [z0, z1) as one layer of tiles.
  void ditherTileLayer(const engine::MixtureGrid& mixtures, const SlabShape& shape, int z0, int z1,
                       std::span<std::uint8_t> slots);

  TileDitherSpec spec_;
  int side_, depth_;
  int tilesX_ = 0, tilesY_ = 0;
  std::optional<tiles::TileChooser> chooser_;
  std::vector<double> target_;         // per tile: sum of moduli, then the mean
  std::vector<std::uint32_t> count_;   // per tile: real voxels
  std::vector<std::uint32_t> choice_;  // per tile: pattern index
  long long nextLayer_ = -1;           // global layer the next slab continues from
};

}  // namespace openfab::dither
