// The paper's test case 1 printed by the engine: the tile-dithered bar
// sample is voxelized, graded and dithered like any print, then pulled by
// the FEA next to its continuous design and the 1x1 threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "core/engine/render.h"
#include "core/fea/tensile_test.h"
#include "core/material/property_field_json.h"
#include "core/material/standard_stages.h"
#include "core/tiles/tile_dither.h"
#include "core/tiles/tile_library.h"
#include "core/world/world_file.h"
#include "tests/support/test_worlds.h"

namespace openfab::tiles {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;
constexpr double kSoft = 7.79e5, kHard = 2.31e8;

struct Bar {
  world::FabWorld world = world::loadFabWorld(kSamples + "/graded-bar-tiles.fab");
  testing::MemorySink sink;

  // Element moduli of the dithered bar, x fastest, layer slowest.
  std::vector<double> render(const std::string& dither) {
    sink = {};
    engine::RenderOptions options;
    options.dither = dither;
    options.stages = material::makeStandardStage;
    engine::render(world, options, sink);
    std::vector<double> modulus;
    for (const auto& [layer, slots] : sink.layers())
      for (auto s : slots) modulus.push_back(s == 1 ? kSoft : s == 2 ? kHard : 0);
    return modulus;
  }
  // The designed moduli at the element centres.
  std::vector<double> continuous() const {
    return atCentres([](const material::PropertyField& field, const glm::dvec3& p) { return field.value(p); });
  }
  // The same design as the slab holds it: the field's hard share in the
  // mixture grid's 2^-15 steps, as a modulus again (what the tile
  // ditherer reads, tile_ditherer.cpp).
  std::vector<double> stored() const {
    return atCentres([](const material::PropertyField& field, const glm::dvec3& p) {
      const float f = float(field.hardShare(p));
      const engine::MaterialSlot slots[2] = {1, 2};
      const float q[2] = {1 - f, f};
      engine::MixtureGrid grid(1, 2);
      grid.set(0, slots, q);
      double hard = 0;
      for (std::size_t i = 0; i < grid.materials(0).size(); ++i)
        if (grid.materials(0)[i] == 2) hard = grid.quantities(0)[i];
      return kSoft + std::min(hard, 1.0) * (kHard - kSoft);
    });
  }
  template <class F>
  std::vector<double> atCentres(F modulusAt) const {
    const material::PropertyField field = material::fromJson(world.objects[0].graded->field, "bar");
    const auto& info = sink.info();
    std::vector<double> modulus;
    for (int z = 0; z < info.layerCount; ++z)
      for (int y = 0; y < info.height; ++y)
        for (int x = 0; x < info.width; ++x)
          modulus.push_back(modulusAt(field, {(info.originVoxel[0] + x + 0.5) * 0.5,
                                              (info.originVoxel[1] + y + 0.5) * 0.5, (z + 0.5) * 0.5}));
    return modulus;
  }
};

// Elongation (m) under 1 N along y, the soft end (low y) clamped.
double pull(const std::vector<double>& modulus) {
  fea::ElasticGrid grid(12, 100, 4, 0.5e-3);
  grid.poisson = 0.45;
  grid.modulus = modulus;
  fea::TensileSetup setup;
  setup.axis = 1;
  setup.support = fea::Support::Clamped;
  return fea::runTensileTest(grid, setup).elongation;
}

TEST(TilePrint, TheTensileBarSampleIsDitheredByItsTileLibrary) {
  Bar bar;
  const std::vector<double> tiles = bar.render("tiles");
  ASSERT_EQ(bar.sink.info().width, 12);
  ASSERT_EQ(bar.sink.info().height, 100);
  ASSERT_EQ(bar.sink.info().layerCount, 4);
  // The engine's slab-by-slab result is the element grid's.
  const TileLibrary library = TileLibrary::load(kSamples + "/tiles/paper-3x3.json");
  const ModulusGrid design{12, 100, 4, bar.stored()};
  const std::vector<std::uint8_t> expected = ditherTiles(design, library.top(), TileDiffusion::Tensile);
  for (std::size_t e = 0; e < tiles.size(); ++e) ASSERT_EQ(tiles[e], expected[e] == 2 ? kHard : kSoft) << e;
}

TEST(TilePrint, TilesStretchLikeTheDesignAndVoxelDitheringDoesNot) {
  Bar bar;
  bar.render("tiles");  // fixes the print's extent for continuous()
  const double target = pull(bar.continuous());
  auto error = [&](const std::string& dither) { return std::abs(pull(bar.render(dither)) - target) / target; };
  const double tiles = error("tiles");
  EXPECT_LT(tiles, 0.3);
  // Voxel error diffusion keeps the volume fraction, not the stiffness: its
  // soft voxels form compliant paths (measured: 6x the design's elongation).
  EXPECT_GT(error("floyd-steinberg"), 10 * tiles);
  EXPECT_GT(error("threshold"), 10.0);  // a soft half in series with a hard one
}

TEST(TilePrint, ThreeDimensionalTilesAreTheSameAtAnySlabSplit) {
  // The bar made 20 layers tall, with 2x2x2 tiles: the engine must end
  // slabs at even layers whatever its plan (the first slab's height follows
  // the thread count), and the tensile error must pass between slabs.
  Bar bar;
  bar.world.objects[0].transform = glm::scale(glm::translate(glm::dmat4(1), {47, 25, 0}), glm::dvec3(6, 50, 10));
  LibraryOptions options;
  options.dimension = 3;
  const auto file = std::filesystem::temp_directory_path() / "openfab-tile-print-3d.json";
  const TileLibrary library = buildLibrary(options);
  library.save(file);
  bar.world.render.tiles->library = file;
  std::vector<double> first;
  for (int threads : {1, 3, 5}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    engine::RenderOptions o;
    o.dither = "tiles";
    o.threads = threads;
    o.stages = material::makeStandardStage;
    bar.sink = {};
    engine::render(bar.world, o, bar.sink);
    ASSERT_EQ(bar.sink.info().layerCount, 20);
    std::vector<double> modulus;
    for (const auto& [layer, slots] : bar.sink.layers())
      for (auto s : slots) modulus.push_back(s == 2 ? kHard : kSoft);
    if (first.empty()) {
      first = modulus;
      const ModulusGrid design{12, 100, 20, bar.stored()};
      const std::vector<std::uint8_t> expected = ditherTiles(design, library.top(), TileDiffusion::Tensile);
      for (std::size_t e = 0; e < modulus.size(); ++e) ASSERT_EQ(modulus[e], expected[e] == 2 ? kHard : kSoft) << e;
    }
    EXPECT_EQ(modulus, first);
  }
}

// The same patterns, and moduli equal up to the FEA's rounding (a change
// in the solver's summation order moves their last digits).
void expectSameLibrary(const TileLibrary& built, const TileLibrary& shipped) {
  ASSERT_EQ(built.levels.size(), shipped.levels.size());
  for (std::size_t n = 0; n < built.levels.size(); ++n) {
    ASSERT_EQ(built.levels[n].size(), shipped.levels[n].size()) << "level " << n;
    for (std::size_t i = 0; i < built.levels[n].size(); ++i) {
      EXPECT_EQ(built.levels[n][i].cells, shipped.levels[n][i].cells) << "level " << n << " pattern " << i;
      EXPECT_NEAR(built.levels[n][i].modulus, shipped.levels[n][i].modulus, 1e-8 * shipped.levels[n][i].modulus);
    }
  }
}

TEST(TilePrint, TheSampleLibrariesAreWhatTheBuildMakes) {
  LibraryOptions three;
  three.side = 3;
  expectSameLibrary(buildLibrary(three), TileLibrary::load(kSamples + "/tiles/paper-3x3.json"));
  LibraryOptions twoLevels;
  twoLevels.levels = 1;
  expectSameLibrary(buildLibrary(twoLevels), TileLibrary::load(kSamples + "/tiles/paper-2x2-level1.json"));
}

}  // namespace
}  // namespace openfab::tiles
