// Surface attributes: texture coordinates read from OBJ files, and the fab
// world's rules (planar projection, tags by normal, constants).
#include "core/world/shape_attributes.h"

#include <gtest/gtest.h>

#include <bit>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"
#include "core/world/world_file.h"

namespace openfab {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

geometry::TriangleMesh cube() { return geometry::readMeshFile(kSamples + "/meshes/cube.obj"); }

float f(std::uint32_t w) { return std::bit_cast<float>(w); }

TEST(ShapeAttributes, ObjTextureCoordinatesArePerCorner) {
  const geometry::TriangleMesh spot = geometry::readMeshFile(kSamples + "/meshes/spot.obj");
  const geometry::CornerAttribute* uv = spot.findAttribute("uv");
  ASSERT_NE(uv, nullptr);
  EXPECT_EQ(uv->components, 2);
  EXPECT_FALSE(uv->integer);
  ASSERT_EQ(uv->words.size(), spot.triangles.size() * 6);
  float lo = 1, hi = 0;
  for (std::uint32_t w : uv->words) {
    lo = std::min(lo, f(w));
    hi = std::max(hi, f(w));
  }
  // The same range as the file's "vt" lines (which stray slightly outside [0, 1]).
  std::ifstream obj(kSamples + "/meshes/spot.obj");
  float fileLo = 1, fileHi = 0;
  for (std::string line; std::getline(obj, line);) {
    if (line.rfind("vt ", 0) != 0) continue;
    std::istringstream in(line.substr(3));
    float u, v;
    in >> u >> v;
    fileLo = std::min({fileLo, u, v});
    fileHi = std::max({fileHi, u, v});
  }
  EXPECT_FLOAT_EQ(lo, fileLo);
  EXPECT_FLOAT_EQ(hi, fileHi);
  EXPECT_GT(hi - lo, 0.5f);
  // The cube has no texture coordinates.
  EXPECT_EQ(cube().findAttribute("uv"), nullptr);
}

TEST(ShapeAttributes, ProjectionAndTagsOnACube) {
  geometry::TriangleMesh m = cube();
  world::applyAttributeRules(nlohmann::json::parse(R"({"uv": {"project": "xy"},
      "face": {"by_normal": [[0, 0, 1], [0, 0, -1]], "otherwise": 2}, "k": {"value": [0.5, 2]}})"), "cube", m);
  const auto* uv = m.findAttribute("uv");
  const auto* face = m.findAttribute("face");
  const auto* k = m.findAttribute("k");
  ASSERT_TRUE(uv && face && k);
  int tags[3] = {0, 0, 0};
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const auto& p = m.positions[m.triangles[t][c]];
      EXPECT_FLOAT_EQ(f(uv->corner(t, c)[0]), float(p.x));  // the unit cube: uv = (x, y)
      EXPECT_FLOAT_EQ(f(uv->corner(t, c)[1]), float(p.y));
      EXPECT_FLOAT_EQ(f(k->corner(t, c)[1]), 2.0f);
      const int tag = static_cast<int>(face->corner(t, c)[0]);
      ASSERT_TRUE(tag >= 0 && tag <= 2);
      ++tags[tag];
    }
  // Two triangles face up, two down, eight sideways.
  EXPECT_EQ(tags[0], 6);
  EXPECT_EQ(tags[1], 6);
  EXPECT_EQ(tags[2], 24);
  EXPECT_TRUE(face->integer);
}

TEST(ShapeAttributes, BadRulesNameTheShapeAndAttribute) {
  auto error = [](const char* rules) {
    geometry::TriangleMesh m = cube();
    try {
      world::applyAttributeRules(nlohmann::json::parse(rules), "world.fab: shape 'card'", m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"uv": {"project": "xx"}})").find("attribute 'uv'"), std::string::npos);
  EXPECT_NE(error(R"({"uv": {"project": "xw"}})").find("'project'"), std::string::npos);
  EXPECT_NE(error(R"({"face": {"by_normal": [[0, 0, 0]]}})").find("must not be zero"), std::string::npos);
  EXPECT_NE(error(R"({"face": {"by_normal": [[0, 0, 1]], "value": 1}})").find("exactly one"), std::string::npos);
  EXPECT_NE(error(R"({"k": {"valeu": 1}})").find("valeu"), std::string::npos);
  EXPECT_NE(error(R"({"k": 3})").find("shape 'card' attribute 'k'"), std::string::npos) << error(R"({"k": 3})");
}

TEST(ShapeAttributes, FabWorldRulesLoadAndRoundTrip) {
  const world::FabWorld w = world::loadFabWorld(kSamples + "/magic-postcard.fab");
  ASSERT_EQ(w.shapes.size(), 1u);
  EXPECT_NE(w.shapes[0].mesh->findAttribute("face"), nullptr);
  const auto again = world::parseFabWorld(world::toJson(w, kSamples).dump(), kSamples + "/again.fab");
  EXPECT_EQ(again.shapes[0].attributeRules, w.shapes[0].attributeRules);
  EXPECT_NE(again.shapes[0].mesh->findAttribute("uv"), nullptr);
}

}  // namespace
}  // namespace openfab
