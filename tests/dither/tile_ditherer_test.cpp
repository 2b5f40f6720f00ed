#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <tbb/task_arena.h>

#include "core/common/error.h"
#include "core/dither/tile_ditherer.h"
#include "core/tiles/tile_dither.h"
#include "core/tiles/tile_library.h"
#include "mixture_fixtures.h"

namespace openfab::dither {
namespace {

using tiles::TileDiffusion;

// A hand-made level-0 library of side 2 with round moduli, soft 1 to hard
// 2^k.
std::vector<tiles::TilePattern> library(int dimension) {
  std::vector<tiles::TilePattern> lib = tiles::levelZeroCandidates(dimension, 2);
  for (std::size_t i = 0; i < lib.size(); ++i) lib[i].modulus = std::pow(2.0, double(i));
  return lib;
}

TileDitherSpec spec(int dimension, TileDiffusion diffusion, int loadAxis = -1) {
  TileDitherSpec s;
  s.patterns = library(dimension);
  s.softModulus = s.patterns.front().modulus;
  s.hardModulus = s.patterns.back().modulus;
  s.softSlot = 1, s.hardSlot = 2;
  s.diffusion = diffusion;
  s.loadAxis = loadAxis;
  return s;
}

// Graded from soft (slot 1) to hard (slot 2) along y and a little along z,
// with a void notch; every voxel of the part holds both materials.
testing::TestPrint gradedBar() {
  testing::TestPrint p{13, 21, 9, 2, nullptr};
  p.mixture = [](int x, int y, int z) {
    if (x > 9 && y > 14 && z < 4) return testing::Mixture{};
    const float t = 0.02f + 0.96f * (float(y) + 0.3f * float(z)) / 23.4f;
    return testing::Mixture{{1, 2}, {1 - t, t}};
  };
  return p;
}

// The same print as an element grid of moduli, for tiles::ditherTiles: the
// hard share as the mixture grid holds it (in 2^-15 steps).
tiles::ModulusGrid moduli(const testing::TestPrint& p, const TileDitherSpec& s) {
  tiles::ModulusGrid g{p.nx, p.ny, p.nz, {}};
  engine::MixtureGrid one(1, 2);
  for (int z = 0; z < p.nz; ++z)
    for (int y = 0; y < p.ny; ++y)
      for (int x = 0; x < p.nx; ++x) {
        const testing::Mixture m = p.mixture(x, y, z);
        if (m.slots.empty()) {
          g.target.push_back(0);
          continue;
        }
        one.set(0, m.slots, m.quantities);
        g.target.push_back(s.softModulus + one.quantities(0)[1] * (s.hardModulus - s.softModulus));
      }
  return g;
}

TEST(TileDitherer, SlabBySlabEqualsTheWholeGridAtAnySplitAndThreadCount) {
  const testing::TestPrint bar = gradedBar();
  for (int dimension : {2, 3})
    for (auto diffusion : {TileDiffusion::None, TileDiffusion::FloydSteinberg, TileDiffusion::Tensile,
                           TileDiffusion::TensileAlongLoad}) {
      SCOPED_TRACE("dimension " + std::to_string(dimension) + " diffusion " + std::to_string(int(diffusion)));
      const TileDitherSpec s = spec(dimension, diffusion, 1);
      // The grid version: materials 1 soft, 2 hard, which are the slots here.
      const std::vector<std::uint8_t> whole = tiles::ditherTiles(moduli(bar, s), s.patterns, diffusion, 1);
      for (int slab : {2, 4, 9})
        for (int threads : {1, 2}) {
          TileDitherer d(s);
          const auto out = tbb::task_arena(threads).execute([&] { return testing::ditherPrint(d, bar, slab); });
          EXPECT_EQ(out, whole) << "slab " << slab << ", " << threads << " threads";
        }
    }
}

TEST(TileDitherer, ThreeDimensionalTilesNeedAlignedSlabs) {
  const testing::TestPrint bar = gradedBar();
  TileDitherer d(spec(3, TileDiffusion::Tensile));
  EXPECT_EQ(d.layerMultiple(), 2);
  EXPECT_THROW(testing::ditherPrint(d, bar, 3), std::logic_error);
  TileDitherer flat(spec(2, TileDiffusion::Tensile));
  EXPECT_EQ(flat.layerMultiple(), 1);
  EXPECT_NO_THROW(testing::ditherPrint(flat, bar, 3));
}

TEST(TileDitherer, PureVoxelsKeepTheirMaterialAndOtherMaterialsAreThresholded) {
  // Left: pure hard; middle: graded a little above soft; right: slots 3
  // and 1 (not the tile pair); a void row.
  testing::TestPrint p{18, 8, 1, 2, nullptr};
  p.mixture = [](int x, int y, int) {
    if (y == 7) return testing::Mixture{};
    if (x < 6) return testing::Mixture{{2}, {1.f}};
    if (x < 12) return testing::Mixture{{1, 2}, {0.8f, 0.2f}};
    return testing::Mixture{{3, 1}, {0.6f, 0.4f}};
  };
  TileDitherer d(spec(2, TileDiffusion::FloydSteinberg));
  const auto out = testing::ditherPrint(d, p, 1);
  int hardInMiddle = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 18; ++x) {
      const int slot = out[y * 18 + x];
      if (y == 7)
        EXPECT_EQ(slot, 0);
      else if (x < 6)
        EXPECT_EQ(slot, 2) << x << "," << y;
      else if (x < 12) {
        EXPECT_TRUE(slot == 1 || slot == 2);
        hardInMiddle += slot == 2;
      } else
        EXPECT_EQ(slot, 3);
    }
  // Target modulus 0.8 + 0.2 * 16 = 4 is the diagonal pattern's: half hard.
  EXPECT_EQ(hardInMiddle, 21);
}

// A library file and a world that uses it, for TileDitherSpec::fromWorld.
struct TileWorld {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "openfab-tile-ditherer-test";
  world::FabWorld world;
  TileWorld() {
    std::filesystem::create_directories(dir);
    tiles::TileLibrary lib;
    lib.options.soft = 1, lib.options.hard = 16;
    lib.levels = {library(2)};
    lib.monotone = {true};
    lib.save(dir / "lib.json");
    world.file = dir / "w.fab";
    world.addMaterial(1, "soft", {255, 255, 255});
    world.addMaterial(4, "hard", {0, 0, 0});
    world.render.tiles = world::TileDitherSettings{dir / "lib.json", 1, 4, "floyd-steinberg", {}, {}};
  }
};

TEST(TileDitherSpec, ReadsTheWorldsSettings) {
  TileWorld t;
  const TileDitherSpec s = TileDitherSpec::fromWorld(t.world);
  EXPECT_EQ(s.softSlot, 1);
  EXPECT_EQ(s.hardSlot, 2);  // material id 4 is the second in the palette
  EXPECT_EQ(s.softModulus, 1);
  EXPECT_EQ(s.hardModulus, 16);
  EXPECT_EQ(s.diffusion, TileDiffusion::FloydSteinberg);
  EXPECT_EQ(s.patterns.size(), 5u);
  EXPECT_EQ(makeDitherer("tiles", t.world)->name(), "tiles");
}

void expectInputError(const world::FabWorld& w, const std::string& part) {
  try {
    TileDitherSpec::fromWorld(w);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("render.tiles"), std::string::npos) << e.what();
  }
}

TEST(TileDitherSpec, NamesTheFieldOfABadSetting) {
  TileWorld t;
  world::FabWorld noTiles = t.world;
  noTiles.render.tiles.reset();
  expectInputError(noTiles, "needs render.tiles");
  world::FabWorld level = t.world;
  level.render.tiles->level = 1;
  expectInputError(level, "field 'level'");
  // A graded object of the pair whose field means other moduli.
  world::FabWorld graded = t.world;
  world::Object o;
  o.name = "bar";
  o.graded = world::GradedBinding{1, 4, {{"soft", 1.0}, {"hard", 20.0}}};
  graded.objects.push_back(o);
  expectInputError(graded, "object 'bar'");
}

}  // namespace
}  // namespace openfab::dither
