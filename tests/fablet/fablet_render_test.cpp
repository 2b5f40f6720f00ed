// Fablets that read the surface: MagicPostcard's front face takes the
// foreground image down to textureDepth (thesis §5.1), @nearest uv on the
// textured spot mesh equals the brute-force nearest uv, and a @nearest
// surface output is @Surface run at the nearest base point, on a flat and
// on a displaced surface (or, when it copies a mesh attribute, that
// attribute: the same bytes).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <span>

#include "core/engine/render.h"
#include "core/fablet/displaced_nearest.h"
#include "core/fablet/fablet_runtime.h"
#include "core/fablet/nearest_surface.h"
#include "core/fablet/texture_binding.h"
#include "core/geometry/mesh_reader.h"
#include "core/gpu/reference/texture.h"
#include "core/world/shape_attributes.h"
#include "core/world/world_file.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/openfl/sample_source.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

using test::runtime;

const std::string kSamples = OPENFAB_SAMPLES;

// A 20 x 20 x 2 mm card at 100 DPI, 0.1 mm layers: 79 x 79 x 20 voxels.
world::FabWorld postcardWorld() { return test::postcardWorld(2.0); }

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

TEST(FabletRender, NearestCopiesOfMeshAttributesGiveTheBytesOfSurfaceOutputs) {
  // MagicPostcard's uvOut and faceOut copy its uv and face, so its volume
  // phase reads those mesh attributes at the nearest point instead of
  // running @Surface there (surface_copies.h). The same fablet with a dead
  // second write to each output keeps them surface outputs; both must
  // render the same bytes.
  std::string source = openfl::readSample("MagicPostcard.ofl");
  const std::string copies = "faceOut = face;";
  ASSERT_NE(source.find(copies), std::string::npos);
  source.replace(source.find(copies), copies.size(), copies + "\n        if (face > 99) { uvOut = uv; faceOut = face; }");
  world::FabWorld outputs = postcardWorld();
  outputs.objects[0].fablet->path = test::writeFablet("postcard-outputs.ofl", source);
  const world::FabWorld copied = postcardWorld();
  const openfl::CompiledFablet compiled = openfl::compileFablet(source, "postcard-outputs.ofl");
  for (const auto& v : compiled.reflection.at("volume").at("nearest")) EXPECT_EQ(v.at("source"), "surface_output");
  EXPECT_EQ(test::render(copied, 2, "floyd-steinberg")->layers(), test::render(outputs, 2, "floyd-steinberg")->layers());
}

// The world's one object, placed in a 40 mm build volume at 100 DPI with
// 0.254 mm layers, bound to `fablet` (materials a and b).
world::FabWorld oneObjectWorld(geometry::TriangleMesh mesh, double scale, const std::string& fablet) {
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  world::Object o;
  o.name = "object";
  o.shape = w.addShape("shape", std::move(mesh));
  o.transform = world::composeTransform(glm::dvec3(scale), glm::dvec3(0), {20, 20, 20});
  o.fablet = world::FabletBinding{fablet, {{"a", "a"}, {"b", "b"}}, std::nullopt};
  w.addObject(o);
  return w;
}

// Runs `stage` on 25 rows of 80 voxels through the middle of the build
// volume and calls check(voxel, its centre, material a's share) for each.
template <class Check>
void forSampledVoxels(engine::VolumeStage& stage, const world::FabWorld& w, Check check) {
  engine::SlabInfo slab;
  slab.columns = 80;
  slab.rows = 1;
  slab.layers = 1;
  slab.originColumn = 40;
  slab.frame = engine::frameOf(w.printer);
  for (int row = 60; row < 100; row += 8)
    for (int layer = 60; layer < 100; layer += 8) {
      slab.originRow = row;
      slab.firstLayer = layer;
      const std::vector<engine::VoxelSpan> spans = {{0, 0, 0, slab.columns}};
      engine::MixtureGrid mixtures(slab.voxelCount(), 2);
      stage.evaluate({slab, spans}, mixtures);
      for (int x = 0; x < slab.columns; ++x) {
        const glm::ivec3 v(slab.originColumn + x, row, layer);
        const glm::vec3 p(slab.frame.centreMm(v.x, 0), slab.frame.centreMm(v.y, 1), slab.frame.centreMm(v.z, 2));
        float share = 0;
        for (int e = 0; e < mixtures.size(x); ++e)
          if (mixtures.materials(x)[e] == 1) share = mixtures.quantities(x)[e];
        check(v, p, share);
      }
    }
}

// The nearest point to p of the world's one placed mesh, by brute force.
NearestPoint bruteNearest(const world::FabWorld& w, const glm::vec3& p) {
  const auto& mesh = *w.shapes[0].mesh;
  const auto placed = w.placedPositions(w.objects[0]);
  NearestPoint best;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    NearestPoint c = NearestSurface::closestOnTriangle(p, glm::vec3(placed[tri[0]]), glm::vec3(placed[tri[1]]),
                                                      glm::vec3(placed[tri[2]]));
    if (c.distance < best.distance) {
      c.triangle = t;
      best = c;
    }
  }
  return best;
}

// A surface output that varies within every base triangle, and a volume
// phase that returns it as material a's share.
float wave(const glm::vec3& q) { return 0.5f + 0.5f * std::sin(1.3f * q.x) * std::cos(0.9f * q.y + 0.4f * q.z); }
// `file` differs per test: CTest runs tests in parallel.
std::filesystem::path waveFablet(const std::string& file, const std::string& displacement) {
  return test::writeFablet(file, "fablet Wave { @uniform { Material a; Material b; }\n"
                           "@Surface(@varying { SurfaceAttributes attr, out float wave }) {\n"
                           "  wave = 0.5 + 0.5 * sin(1.3 * attr.position.x) * cos(0.9 * attr.position.y + 0.4 * attr.position.z);\n"
                           "  return " + displacement + "; }\n"
                           "@Volume(@varying { VolumeAttributes attr, @nearest float wave }) {\n"
                           "  MaterialComposition mc; mc.Set(a, wave); mc.Set(b, 1.0 - wave); return mc; } }\n");
}

TEST(FabletRender, NearestUvOnTheSpotMeshMatchesBruteForce) {
  // The nearest u comes back as material a's share.
  const auto path = test::writeFablet("uv.ofl", "fablet Uv { @uniform { Material a; Material b; }\n"
                         "@Volume(@varying { VolumeAttributes attr, @nearest float2 uv }) {\n"
                         "  MaterialComposition mc; mc.Set(a, uv.x); mc.Set(b, 1.0 - uv.x); return mc; } }\n");
  const world::FabWorld w = oneObjectWorld(geometry::readMeshFile(kSamples + "/meshes/spot.obj"), 15, path);
  const geometry::CornerAttribute* uv = w.shapes[0].mesh->findAttribute("uv");
  ASSERT_NE(uv, nullptr);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  int checked = 0, agree = 0;
  forSampledVoxels(*stage, w, [&](const glm::ivec3&, const glm::vec3& p, float share) {
    const NearestPoint best = bruteNearest(w, p);
    float u = 0;
    for (int c = 0; c < 3; ++c) u += best.weights[c] * std::bit_cast<float>(uv->corner(best.triangle, c)[0]);
    ++checked;
    agree += std::abs(share - u) < 1e-3f;
  });
  EXPECT_EQ(checked, 25 * 80);
  // Equidistant triangles on different sides of a texture seam may give
  // different uv; those are rare.
  EXPECT_GE(agree, checked * 0.99) << agree << " of " << checked;
}

TEST(FabletRender, NearestSurfaceOutputIsTheSurfacePhaseAtTheNearestPoint) {
  // On the box's 12 triangles, values interpolated from the corners would
  // miss the wave: @nearest must read @Surface run at the nearest point.
  const world::FabWorld w = oneObjectWorld(testing::boxMesh({-1, -1, -1}, {1, 1, 1}), 8, waveFablet("flat-wave.ofl", "float3(0.0)"));
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  const auto& mesh = *w.shapes[0].mesh;
  const auto placed = w.placedPositions(w.objects[0]);
  int checked = 0, agree = 0;
  double largestCornerError = 0;
  forSampledVoxels(*stage, w, [&](const glm::ivec3&, const glm::vec3& p, float share) {
    const NearestPoint best = bruteNearest(w, p);
    ++checked;
    agree += std::abs(share - wave(best.point)) < 2e-3f;
    float interpolated = 0;
    for (int c = 0; c < 3; ++c) interpolated += best.weights[c] * wave(glm::vec3(placed[mesh.triangles[best.triangle][c]]));
    largestCornerError = std::max(largestCornerError, double(std::abs(interpolated - wave(best.point))));
  });
  EXPECT_EQ(checked, 25 * 80);
  // The test tells the two apart: corner interpolation is far off.
  EXPECT_GT(largestCornerError, 0.2);
  // Voxels equidistant from two faces may take either; those are few.
  EXPECT_GE(agree, checked * 0.98) << agree << " of " << checked;
}

TEST(FabletRender, NearestSurfaceOutputOfADisplacedSurfaceIsReadAtTheBasePointUnderTheHit) {
  // Displaced outwards by a relief, so nearest points are on micro
  // geometry; the output is @Surface at the base point under the hit.
  const world::FabWorld w = oneObjectWorld(testing::sphereMesh({0, 0, 0}, 1, 8), 8,
                                           waveFablet("displaced-wave.ofl", "attr.n * (0.4 + 0.3 * sin(2.0 * attr.position.x))"));
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  tessellate::SurfacePhase* phase = stage->surfacePhase();
  ASSERT_NE(phase, nullptr);
  ASSERT_GT(phase->bound(), 0.5);
  DisplacedNearest reference(*phase, engine::frameOf(w.printer));
  int checked = 0, agree = 0;
  forSampledVoxels(*stage, w, [&](const glm::ivec3& v, const glm::vec3&, float share) {
    reference.prepare(std::span(&v, 1));
    const NearestPoint hit = reference.query(v);
    const glm::vec3 base(phase->frames().position({hit.triangle, glm::dvec3(hit.weights)}));
    ++checked;
    agree += std::abs(share - wave(base)) < 2e-3f;
  });
  EXPECT_EQ(checked, 25 * 80);
  EXPECT_GE(agree, checked * 0.98) << agree << " of " << checked;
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
