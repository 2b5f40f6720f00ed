// Fablets that read the surface: MagicPostcard's front face takes the
// foreground image down to textureDepth (thesis §5.1), and @nearest uv on
// the textured spot mesh equals the brute-force nearest uv.
#include <gtest/gtest.h>

#include <bit>
#include <fstream>

#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/fablet/nearest_surface.h"
#include "core/fablet/texture_binding.h"
#include "core/geometry/mesh_reader.h"
#include "core/gpu/reference/texture.h"
#include "core/world/shape_attributes.h"
#include "core/world/world_file.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

using test::runtime;

const std::string kSamples = OPENFAB_SAMPLES;

// A 20 x 20 x 2 mm card at 100 DPI, 0.1 mm layers: 79 x 79 x 20 voxels.
world::FabWorld postcardWorld() {
  world::FabWorld w = testing::emptyWorld(100, 0.1, {40, 40, 10});
  w.textures.push_back({"spot", kSamples + "/meshes/spot_texture.png", 1024, 1024, 3});
  geometry::TriangleMesh card = testing::boxMesh({0, 0, 0}, {20, 20, 2});
  world::applyAttributeRules(nlohmann::json::parse(R"({"uv": {"project": "xy"},
      "face": {"by_normal": [[0, 0, 1], [0, 0, -1]], "otherwise": 2}})"),
                             "card", card);
  world::Object o;
  o.name = "postcard";
  o.shape = w.addShape("card", std::move(card));
  // 1 mm above the plate: the back face's relief grows downwards.
  o.transform = world::composeTransform(glm::dvec3(1), glm::dvec3(0), {5, 5, 1});
  o.fablet = world::FabletBinding{
      kSamples + "/fablets/MagicPostcard.ofl",
      {{"border", {0.05, 0.05}}, {"textureDepth", 0.3}, {"maxThickness", 1.0}, {"fg", "spot"}, {"bg", "spot"},
       {"white", "a"}, {"black", "b"}},
      std::nullopt};
  w.addObject(o);
  return w;
}

// The postcard's texture uniform `name` as the C++ reference samples it.
struct ReferenceTexture {
  BoundTextures bound;
  gpu::reference::Texture texture;
};
ReferenceTexture referenceTexture(const world::FabWorld& w, const std::string& name) {
  nlohmann::json values = w.objects[0].fablet->uniforms;
  nlohmann::json reflection = {{"uniforms", {{{"name", name}, {"kind", "texture2d"}, {"offset", 0}}}}};
  ReferenceTexture r{bindTextures(reflection, values, w, "test"), {}};
  const auto& d = r.bound.descriptors[0].second;
  r.texture = {r.bound.texels, d[0], d[1], d[2], 1, d[3], gpu::reference::Wrap::Clamp};
  return r;
}

TEST(FabletRender, MagicPostcardFrontFaceCarriesTheForegroundToTextureDepth) {
  const world::FabWorld w = postcardWorld();
  const test::Rendered r = test::renderThreshold(w);
  const testing::MemorySink& sink = *r.sink;
  ASSERT_EQ(sink.layers().size(), 30u);

  // The expected front: white = L, black = 1 - L with L the red channel of
  // the image at the voxel's uv; threshold dithering makes it black where L < 0.5.
  const ReferenceTexture fg = referenceTexture(w, "fg");
  const gpu::reference::Texture& texture = fg.texture;

  const double voxel = 25.4 / 100;
  int front = 0, agree = 0, blackBelow = 0;
  for (const auto& [layer, slots] : sink.layers()) {
    const double depth = 3.0 - (layer + 0.5) * 0.1;
    for (int j = 0; j < sink.info().height; ++j)
      for (int i = 0; i < sink.info().width; ++i) {
        const int slot = sink.at(i + sink.info().originVoxel[0], j + sink.info().originVoxel[1], layer);
        if (slot == 0) continue;
        const double x = (i + sink.info().originVoxel[0] + 0.5) * voxel - 5, y = (j + sink.info().originVoxel[1] + 0.5) * voxel - 5;
        const double side = std::min({x, y, 20 - x, 20 - y});
        if (depth > 0.3 || side < depth) {
          blackBelow += slot == 2;  // deeper than textureDepth, or nearest to a side: plain white
          continue;
        }
        const float L = gpu::reference::textureBilinear(texture, glm::vec2(x / 20, y / 20), 0).r;
        ++front;
        agree += (slot == 2) == (L < 0.5f);
      }
  }
  EXPECT_EQ(blackBelow, 0);
  EXPECT_GT(front, 3 * 70 * 70);  // three layers within 0.3 mm of the front
  EXPECT_GE(agree, front * 0.995) << agree << " of " << front;
  EXPECT_GT(sink.count(2), 600);  // the spot texture's black patches (about 8 % of the front)
}

TEST(FabletRender, MagicPostcardBackFaceReliefFollowsTheBackground) {
  // The thesis's postcard thickens its back face by sqrt(1 - L) * maxThickness
  // (L: the background image) and by maxThickness in the border: the card's
  // thickness column by column is the image, printed as relief.
  const world::FabWorld w = postcardWorld();
  const test::Rendered r = test::renderThreshold(w);
  const testing::MemorySink& sink = *r.sink;
  EXPECT_EQ(r.stats.openRows, 0);  // the displaced surface is closed
  const ReferenceTexture bg = referenceTexture(w, "bg");
  const gpu::reference::Texture& texture = bg.texture;

  const double voxel = 25.4 / 100;
  int border = 0, borderFull = 0, inner = 0, innerClose = 0;
  for (int j = 0; j < sink.info().height; ++j)
    for (int i = 0; i < sink.info().width; ++i) {
      const int col = i + sink.info().originVoxel[0], row = j + sink.info().originVoxel[1];
      const double x = (col + 0.5) * voxel - 5, y = (row + 0.5) * voxel - 5;
      if (std::min({x, y, 20 - x, 20 - y}) < 0.3) continue;  // the sides' own ramp
      int filled = 0;
      for (const auto& [layer, slots] : sink.layers()) filled += sink.at(col, row, layer) != 0;
      const double thickness = filled * 0.1;
      const double u = x / 20, v = y / 20;
      if (u < 0.04 || u > 0.96 || v < 0.04 || v > 0.96) {
        ++border;
        borderFull += std::abs(thickness - 3.0) <= 0.1;
      } else if (u > 0.06 && u < 0.94 && v > 0.06 && v < 0.94) {
        const float L = gpu::reference::textureBilinear(texture, glm::vec2(u, v), 0).r;
        ++inner;
        innerClose += std::abs(thickness - (2.0 + std::sqrt(1.0 - L))) <= 0.25;
      }
    }
  EXPECT_GT(border, 500);
  EXPECT_EQ(borderFull, border);
  EXPECT_GT(inner, 60 * 60);
  // Filtering: the kernel samples the mip level of a micropolygon's
  // footprint, the reference the full-resolution image.
  EXPECT_GE(innerClose, inner * 0.95) << innerClose << " of " << inner;
}

TEST(FabletRender, NearestQueriesGiveTheSameBytesOnOneAndTwoThreads) {
  const world::FabWorld w = postcardWorld();
  EXPECT_EQ(test::render(w, 1, "floyd-steinberg")->layers(), test::render(w, 2, "floyd-steinberg")->layers());
}

TEST(FabletRender, NearestUvOnTheSpotMeshMatchesBruteForce) {
  // The nearest u comes back as material a's share.
  const auto path = test::writeFablet("uv.ofl", "fablet Uv { @uniform { Material a; Material b; }\n"
                         "@Volume(@varying { VolumeAttributes attr, @nearest float2 uv }) {\n"
                         "  MaterialComposition mc; mc.Set(a, uv.x); mc.Set(b, 1.0 - uv.x); return mc; } }\n");
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  world::Object o;
  o.name = "spot";
  o.shape = w.addShape("spot", geometry::readMeshFile(kSamples + "/meshes/spot.obj"));
  o.transform = world::composeTransform(glm::dvec3(15), glm::dvec3(0), {20, 20, 20});
  o.fablet = world::FabletBinding{path, {{"a", "a"}, {"b", "b"}}, std::nullopt};
  w.addObject(o);
  auto stage = runtime()->makeStage(w, w.objects[0], {});

  // Brute force over the placed mesh.
  const auto& mesh = *w.shapes[0].mesh;
  const geometry::CornerAttribute* uv = mesh.findAttribute("uv");
  ASSERT_NE(uv, nullptr);
  std::vector<glm::vec3> placed;
  for (const auto& p : w.placedPositions(w.objects[0])) placed.emplace_back(p);

  engine::SlabInfo slab;
  slab.columns = 80;
  slab.rows = 1;
  slab.layers = 1;
  slab.originColumn = 40;
  slab.frame = engine::frameOf(w.printer);
  int checked = 0, agree = 0;
  for (int row = 60; row < 100; row += 8)
    for (int layer = 60; layer < 100; layer += 8) {
      slab.originRow = row;
      slab.firstLayer = layer;
      const std::vector<engine::VoxelSpan> spans = {{0, 0, 0, slab.columns}};
      engine::MixtureGrid mixtures(slab.voxelCount(), 2);
      stage->evaluate({slab, spans}, mixtures);
      for (int x = 0; x < slab.columns; ++x) {
        const glm::vec3 p(slab.frame.centreMm(slab.originColumn + x, 0), slab.frame.centreMm(row, 1),
                          slab.frame.centreMm(layer, 2));
        NearestPoint best;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
          const auto& tri = mesh.triangles[t];
          NearestPoint c = NearestSurface::closestOnTriangle(p, placed[tri[0]], placed[tri[1]], placed[tri[2]]);
          if (c.distance < best.distance) {
            c.triangle = t;
            best = c;
          }
        }
        float u = 0;
        for (int c = 0; c < 3; ++c) u += best.weights[c] * std::bit_cast<float>(uv->corner(best.triangle, c)[0]);
        float got = 0;
        for (int e = 0; e < mixtures.size(x); ++e)
          if (mixtures.materials(x)[e] == 1) got = mixtures.quantities(x)[e];
        ++checked;
        agree += std::abs(got - u) < 1e-3f;
      }
    }
  EXPECT_EQ(checked, 25 * 80);
  // Equidistant triangles on different sides of a texture seam may give
  // different uv; those are rare.
  EXPECT_GE(agree, checked * 0.99) << agree << " of " << checked;
}

TEST(FabletRender, MissingMeshAttributeIsNamed) {
  world::FabWorld w = postcardWorld();
  w.shapes[0].mesh = std::make_shared<geometry::TriangleMesh>(testing::boxMesh({0, 0, 0}, {20, 20, 2}));
  try {
    runtime()->makeStage(w, w.objects[0], {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object 'postcard'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mesh attribute 'uv'"), std::string::npos) << e.what();
  }
}

TEST(FabletRender, UnknownTextureIsNamed) {
  world::FabWorld w = postcardWorld();
  w.objects[0].fablet->uniforms["bg"] = "nosuch";
  try {
    runtime()->makeStage(w, w.objects[0], {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("uniform 'bg'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown texture 'nosuch'"), std::string::npos) << e.what();
  }
}

TEST(FabletRender, SampleWorldsLoadAndBind) {
  int fablets = 0, displaced = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSamples)) {
    if (entry.path().extension() != ".fab") continue;
    const world::FabWorld w = world::loadFabWorld(entry.path());
    for (const auto& o : w.objects) {
      if (!o.fablet) continue;
      ++fablets;
      auto stage = runtime()->makeStage(w, o, {});
      ASSERT_NE(stage, nullptr) << entry.path();
      displaced += stage->surfacePhase() && stage->surfacePhase()->bound() > 0;
    }
  }
  EXPECT_GE(fablets, 11);
  EXPECT_GE(displaced, 3);  // the postcard, the insect, the spiky armadillo
}

}  // namespace
}  // namespace openfab::fablet
