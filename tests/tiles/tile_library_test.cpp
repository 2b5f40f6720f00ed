#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/tiles/tile_library.h"

namespace openfab::tiles {
namespace {

TEST(TileLibrary, LevelsAreMonotoneBetweenSoftAndHard) {
  LibraryOptions o;
  o.levels = 1;
  const TileLibrary lib = buildLibrary(o);
  ASSERT_EQ(lib.levels.size(), 2u);
  EXPECT_EQ(lib.levels[0].size(), 5u);
  EXPECT_NEAR(lib.levels[0].front().modulus, o.soft, 0.01 * o.soft);
  EXPECT_NEAR(lib.levels[0].back().modulus, o.hard, 0.01 * o.hard);
  for (const auto& level : lib.levels)
    for (std::size_t i = 1; i < level.size(); ++i) EXPECT_GT(level[i].modulus, level[i - 1].modulus);
  EXPECT_GT(lib.levels[1].size(), lib.levels[0].size());
  EXPECT_EQ(lib.levels[1].front().side, 4);
}

TEST(TileLibrary, FileRoundTripsAndChecksItsVersion) {
  const TileLibrary lib = buildLibrary({});
  const auto path = std::filesystem::temp_directory_path() / "openfab-tile-library-test.json";
  lib.save(path);
  const TileLibrary back = TileLibrary::load(path);
  ASSERT_EQ(back.levels[0].size(), lib.levels[0].size());
  EXPECT_EQ(back.levels[0][2].cells, lib.levels[0][2].cells);
  EXPECT_DOUBLE_EQ(back.levels[0][2].modulus, lib.levels[0][2].modulus);
  nlohmann::json j = lib.toJson();
  j["version"] = 99;
  EXPECT_THROW(TileLibrary::fromJson(j, "lib.json"), InputError);
  j = lib.toJson();
  j["levels"][0]["patterns"][1]["cells"] = "01x1";
  try {
    TileLibrary::fromJson(j, "lib.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("levels[0]: patterns[1]: field 'cells'"), std::string::npos);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace openfab::tiles
