#include "core/world/world_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"

namespace openfab {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

std::string printer() {
  return R"("printer": {"resolution_dpi": [300, 300], "layer_thickness_mm": 0.05, "build_volume_mm": [200, 200, 100],
            "materials": [{"id": 1, "name": "white", "color": "#ffffff"}, {"id": 7, "color": [0, 0, 0]}]})";
}

world::FabWorld parse(const std::string& body) {
  return world::parseFabWorld("{" + printer() + "," + body + "}", kSamples + "/test.fab");
}

TEST(WorldFile, EverySampleLoads) {
  int samples = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    if (entry.path().extension() != ".fab") continue;
    SCOPED_TRACE(entry.path().string());
    world::FabWorld w = world::loadFabWorld(entry.path());
    EXPECT_FALSE(w.objects.empty());
    ++samples;
  }
  EXPECT_GE(samples, 18);
}

TEST(WorldFile, FabletFilesAreThoseTheLoadedWorldBinds) {
  int withFablets = 0, without = 0, shared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    if (entry.path().extension() != ".fab") continue;
    SCOPED_TRACE(entry.path().string());
    const world::FabWorld w = world::loadFabWorld(entry.path());
    std::vector<std::filesystem::path> bound;
    for (const auto& o : w.objects)
      if (o.fablet && std::find(bound.begin(), bound.end(), o.fablet->path) == bound.end())
        bound.push_back(o.fablet->path);
      else if (o.fablet)
        ++shared;
    EXPECT_EQ(world::fabletFiles(entry.path()), bound);
    (bound.empty() ? without : withFablets) += 1;
  }
  EXPECT_GT(withFablets, 0);
  EXPECT_GT(without, 0);
  EXPECT_GT(shared, 0);  // the marble table: one fablet on nine objects, named once
  // What cannot be read names none; loading it says why.
  const auto dir = std::filesystem::temp_directory_path() / ("openfab-binds-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cut.fab") << R"({"objects": [{"fablet": {"file": "a.ofl"})";
  EXPECT_TRUE(world::fabletFiles(dir / "cut.fab").empty());
  EXPECT_TRUE(world::fabletFiles(dir / "missing.fab").empty());
  std::filesystem::remove_all(dir);
}

TEST(WorldFile, SyntaxErrorNamesLineAndColumn) {
  const std::string text = "{\n  \"openfab\": 1,\n  \"printer\": {,\n}";
  try {
    world::parseFabWorld(text, "bad.fab");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "bad.fab:3:15") << e.what();
  }
}

TEST(WorldFile, UnknownMaterialNamesObjectAndField) {
  try {
    parse(R"("shapes": [{"name": "s", "file": "meshes/cube.obj"}],
             "objects": [{"name": "thing", "shape": "s", "material": 9}])");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object 'thing'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'material': unknown material id 9"), std::string::npos) << e.what();
  }
}

TEST(WorldFile, TransformsInstancesAndMatrix) {
  auto w = parse(R"("shapes": [{"name": "s", "file": "meshes/cube.obj", "units": "cm"}],
                    "objects": [
                      {"name": "row", "shape": "s", "material": 1,
                       "instances": [{"translate": [10, 10, 0]}, {"translate": [30, 10, 0], "rotate_deg": [0, 0, 90]}]},
                      {"name": "m", "shape": "s", "material": 7, "priority": 3,
                       "transform": {"matrix": [1,0,0,50, 0,1,0,60, 0,0,1,5, 0,0,0,1]}}])");
  ASSERT_EQ(w.objects.size(), 3u);
  EXPECT_EQ(w.objects[0].name, "row[0]");
  EXPECT_EQ(w.objects[1].name, "row[1]");
  // The cube is 1 cm = 10 mm; the second instance is rotated 90 degrees about z.
  const glm::dvec4 corner = w.objects[1].transform * glm::dvec4(10, 0, 0, 1);
  EXPECT_NEAR(corner.x, 30, 1e-9);
  EXPECT_NEAR(corner.y, 20, 1e-9);
  EXPECT_NEAR((w.objects[2].transform * glm::dvec4(0, 0, 0, 1)).x, 50, 1e-12);
  EXPECT_EQ(w.objects[2].priority, 3);
}

TEST(WorldFile, PlaceAtPutsTheShapeOnThePlate) {
  auto w = parse(R"("shapes": [{"name": "b", "file": "meshes/bunny-closed-6k.obj"}],
                    "objects": [{"name": "b", "shape": "b", "material": 1,
                                 "transform": {"fit_height_mm": 40, "rotate_deg": [90, 0, 0], "place_at": [100, 50]}}])");
  geometry::Box3 box;
  for (const auto& p : w.shapes[0].mesh->positions) box.extend(glm::dvec3(w.objects[0].transform * glm::dvec4(p, 1)));
  EXPECT_NEAR(box.lo.z, 0, 1e-9);
  EXPECT_NEAR(box.hi.z - box.lo.z, 40, 1e-9);
  EXPECT_NEAR(0.5 * (box.lo.x + box.hi.x), 100, 1e-9);
  EXPECT_NEAR(0.5 * (box.lo.y + box.hi.y), 50, 1e-9);
}

TEST(WorldFile, RoundTripsThroughJson) {
  auto w = world::loadFabWorld(kSamples + "/default.fab");
  auto text = world::toJson(w, kSamples).dump();
  auto again = world::parseFabWorld(text, kSamples + "/again.fab");
  ASSERT_EQ(again.objects.size(), w.objects.size());
  for (std::size_t i = 0; i < w.objects.size(); ++i) {
    EXPECT_EQ(again.objects[i].priority, w.objects[i].priority);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(again.objects[i].transform[c][r], w.objects[i].transform[c][r], 1e-12);
  }
}

TEST(WorldFile, CodeBuiltWorldGetsTheSameValidation) {
  world::FabWorld w;
  w.addMaterial(1, "a", {1, 2, 3});
  w.addMaterial(1, "b", {1, 2, 3});
  EXPECT_THROW(w.validate(), InputError);
}

}  // namespace
}  // namespace openfab

namespace openfab {
namespace {

std::string tileRender(const std::string& tiles) {
  return R"("shapes": [{"name": "s", "file": "meshes/cube.obj"}],
            "objects": [{"name": "o", "shape": "s", "material": 1}],
            "render": {"dither": "tiles", "tiles": )" + tiles + "}";
}

TEST(WorldFile, TileDitherSettingsRoundTrip) {
  auto w = parse(tileRender(R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 7,
                                "diffusion": "tensile-along-load", "load_axis": "y", "level": 0})"));
  ASSERT_TRUE(w.render.tiles);
  EXPECT_EQ(w.render.tiles->library, std::filesystem::path(kSamples) / "tiles/paper-3x3.json");
  EXPECT_EQ(w.render.tiles->hardMaterialId, 7);
  EXPECT_EQ(w.render.tiles->loadAxis, 1);
  EXPECT_EQ(w.render.tiles->level, 0);
  const auto again = world::parseFabWorld(world::toJson(w, kSamples).dump(), kSamples + "/again.fab");
  ASSERT_TRUE(again.render.tiles);
  EXPECT_EQ(again.render.tiles->library, w.render.tiles->library);
  EXPECT_EQ(again.render.tiles->diffusion, "tensile-along-load");
  EXPECT_EQ(again.render.tiles->loadAxis, 1);
}

TEST(WorldFile, BadTileDitherSettingsNameTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"library": "tiles/none.json", "soft": 1, "hard": 7})", "field 'library': file not found"},
      {R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 7, "diffusion": "jarvis"})", "field 'diffusion'"},
      {R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 7, "diffusion": "tensile-along-load"})",
       "field 'load_axis'"},
      {R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 3})", "field 'hard': unknown material id 3"},
      {R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 1})", "same material"},
      {R"({"library": "tiles/paper-3x3.json", "soft": 1, "hard": 7, "levels": 1})", "levels"}};
  for (const auto& [tiles, message] : cases) {
    SCOPED_TRACE(tiles);
    try {
      parse(tileRender(tiles));
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("render.tiles"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace openfab
