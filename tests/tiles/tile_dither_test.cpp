#include <gtest/gtest.h>

#include "core/tiles/tile_dither.h"

namespace openfab::tiles {
namespace {

// A hand-made 2x2 library with round moduli.
std::vector<TilePattern> library() {
  std::vector<TilePattern> lib = levelZeroCandidates(2, 2);
  const double moduli[] = {1, 2, 4, 8, 16};
  for (std::size_t i = 0; i < lib.size(); ++i) lib[i].modulus = moduli[i];
  return lib;
}

TEST(TileDither, PicksTheClosestPatternAndSkipsDummyElements) {
  ModulusGrid g{5, 3, 1, std::vector<double>(15, 4.0)};
  g.target[14] = 0;  // outside the part
  const auto out = ditherTiles(g, library(), TileDiffusion::None);
  // Tile (0,0) uses pattern 2, the diagonal: hard at (0,0) and (1,1).
  EXPECT_EQ(out[0], 2);
  EXPECT_EQ(out[1], 1);
  EXPECT_EQ(out[6], 2);
  EXPECT_EQ(out[14], 0);  // never printed
  for (std::size_t e = 0; e < 14; ++e) EXPECT_NE(out[e], 0);
}

TEST(TileDither, ClosestPatternRoundsToNearestModulus) {
  const auto lib = library();
  EXPECT_EQ(closestPattern(lib, 0.5), 0u);
  EXPECT_EQ(closestPattern(lib, 2.9), 1u);
  EXPECT_EQ(closestPattern(lib, 3.1), 2u);
  EXPECT_EQ(closestPattern(lib, 99), 4u);
}

// Series compliance of a row of tiles along x: sum of 1/E.
double rowCompliance(const std::vector<std::uint8_t>& out, const std::vector<TilePattern>& lib, int tiles) {
  double c = 0;
  for (int t = 0; t < tiles; ++t) {
    int hard = 0;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) hard += out[y * tiles * 2 + t * 2 + x] == 2;
    c += 1 / lib[hard].modulus;  // pattern k has k hard cells
  }
  return c;
}

TEST(TileDither, TensileDiffusionKeepsTheChainsCompliance) {
  // Target 3 everywhere, between patterns 2 and 4: closest choice gives
  // all 2s or 4s; tensile diffusion alternates so that the row's
  // compliance (its elongation under load) matches 1/3 per tile.
  const int tiles = 30;
  ModulusGrid g{2 * tiles, 2, 1, std::vector<double>(4 * tiles, 3.0)};
  const auto lib = library();
  const double target = tiles / 3.0;
  const double closest = rowCompliance(ditherTiles(g, lib, TileDiffusion::None), lib, tiles);
  const double tensile = rowCompliance(ditherTiles(g, lib, TileDiffusion::Tensile), lib, tiles);
  const double fs = rowCompliance(ditherTiles(g, lib, TileDiffusion::FloydSteinberg), lib, tiles);
  EXPECT_LT(std::abs(tensile - target), 0.03 * target);
  EXPECT_LT(std::abs(tensile - target), std::abs(closest - target));
  EXPECT_LT(std::abs(tensile - target), std::abs(fs - target));  // FS matches the mean modulus instead
  // Along a chain pulled along x the variant is the paper's rule.
  const double alongLoad = rowCompliance(ditherTiles(g, lib, TileDiffusion::TensileAlongLoad, 0), lib, tiles);
  EXPECT_LT(std::abs(alongLoad - target), 0.03 * target);
}

// Mean tile modulus of a dithered 2x2-tile grid with `across` tiles per row.
double meanTileModulus(const std::vector<std::uint8_t>& out, const std::vector<TilePattern>& lib, int across,
                       int along) {
  double sum = 0;
  for (int row = 0; row < along; ++row)
    for (int tile = 0; tile < across; ++tile) {
      int hard = 0;
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) hard += out[(row * 2 + y) * across * 2 + tile * 2 + x] == 2;
      sum += lib[hard].modulus;
    }
  return sum / (across * along);
}

TEST(TileDither, AlongLoadVariantDoesNotOverStiffenCrossSections) {
  // Pulled along y, tiles side by side act in parallel and their moduli
  // add. The paper's rule diffuses compliance sideways too, which drives
  // mixed rows towards the stiff pattern; the variant stays near the
  // target modulus.
  const int across = 20, along = 10;
  ModulusGrid g{2 * across, 2 * along, 1, std::vector<double>(4 * across * along, 10.0)};
  const auto lib = library();
  const double paper = meanTileModulus(ditherTiles(g, lib, TileDiffusion::Tensile), lib, across, along);
  const double variant = meanTileModulus(ditherTiles(g, lib, TileDiffusion::TensileAlongLoad, 1), lib, across, along);
  EXPECT_LT(std::abs(variant - 10), std::abs(paper - 10));
}

}  // namespace
}  // namespace openfab::tiles
