// Renders with a distance band (distance_band.h) give the bytes of exact
// queries everywhere (on displaced surfaces, up to the quarter-voxel
// tolerance of their distances). Each sample fablet is rendered as written and as a
// twin the analysis cannot bound (a threshold plus 0 * p.x, the same
// number), once on a base mesh and once on a displaced surface.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/fablet/displaced_nearest.h"
#include "core/fablet/fablet_volume_stage.h"
#include "core/geometry/mesh_reader.h"
#include "core/world/transform.h"
#include "tests/fablet/fablet_test_support.h"

namespace openfab::fablet {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `fablet` with `from` replaced by `to` in its source, written to a file.
std::filesystem::path twin(const std::string& fablet, const std::string& from, const std::string& to) {
  std::string source = readText(kSamples + "/fablets/" + fablet);
  const std::size_t at = source.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  source.replace(at, from.size(), to);
  // Named by its text: tests run in parallel, and two twins of one fablet
  // must not overwrite each other.
  return test::writeFablet(std::to_string(std::hash<std::string>{}(source)) + fablet, source);
}

// The bunny, 30 mm tall, at 0.3 mm voxels with `fablet`.
world::FabWorld bunnyWith(const std::filesystem::path& fablet, nlohmann::json uniforms) {
  world::FabWorld w = testing::emptyWorld(84.6667, 0.3, {50, 50, 50});
  world::Object o;
  o.name = "bunny";
  o.shape = w.addShape("bunny", geometry::readMeshFile(kSamples + "/meshes/bunny-closed-6k.obj"));
  const glm::dvec3 box = w.shapes[o.shape].mesh->bounds().size();
  o.transform = world::composeTransform(glm::dvec3(30 / box.y), glm::dvec3(0), {25, 25, 12});
  o.fablet = world::FabletBinding{fablet, std::move(uniforms), std::nullopt};
  w.addObject(o);
  return w;
}

Exactness exactnessOf(const world::FabWorld& w) {
  auto stage = test::runtime()->makeStage(w, w.objects[0], {});
  return dynamic_cast<FabletVolumeStage&>(*stage).nearestUse().exactness;
}

// Build-volume voxels where the two renders differ.
std::vector<glm::ivec3> differences(const testing::MemorySink& a, const testing::MemorySink& b) {
  std::vector<glm::ivec3> out;
  EXPECT_EQ(a.layers().size(), b.layers().size());
  for (const auto& [layer, slots] : a.layers())
    for (std::size_t i = 0; i < slots.size(); ++i)
      if (slots[i] != b.layers().at(layer)[i])
        out.push_back({a.info().originVoxel[0] + int(i % a.info().width), a.info().originVoxel[1] + int(i / a.info().width),
                       layer});
  return out;
}

std::unique_ptr<testing::MemorySink> render(const world::FabWorld& w) {
  auto sink = test::render(w, 2, "threshold");
  EXPECT_GT(sink->count(1), 1000);
  EXPECT_GT(sink->count(2), 1000);
  return sink;
}

// Each voxel in `differ` lies within `tolerance` (displaced distances'
// quarter voxel) of `depth` from the displaced surface of `w`'s object.
void expectAllNearTheDepth(const world::FabWorld& w, const std::vector<glm::ivec3>& differ, float depth, float tolerance) {
  auto stage = test::runtime()->makeStage(w, w.objects[0], {});
  DisplacedNearest reference(*stage->surfacePhase(), engine::frameOf(w.printer));
  reference.prepare(differ);
  for (const glm::ivec3& v : differ)
    ASSERT_NEAR(std::abs(reference.query(v).distance), depth, tolerance + 1e-4f) << v.x << "," << v.y << "," << v.z;
}

TEST(DistanceBandRender, GradedShellOnTheBaseMeshMatchesExactQueries) {
  const nlohmann::json shell = {{"skin", "a"}, {"core", "b"}, {"shell", 0.6}, {"grading", 0.9}};
  world::FabWorld bounded = bunnyWith(kSamples + "/fablets/DistanceShell.ofl", shell);
  world::FabWorld exact = bunnyWith(twin("DistanceShell.ofl", "float depth = -distance(attr.voxelCenter);",
                                         "float depth = -distance(attr.voxelCenter) + 0.0 * attr.voxelCenter.x;"),
                                    shell);
  EXPECT_FLOAT_EQ(exactnessOf(bounded).band, 1.5f);
  EXPECT_EQ(exactnessOf(bounded).enough, 0.0f);  // the grading reads the distance itself
  EXPECT_EQ(exactnessOf(exact).band, std::numeric_limits<float>::infinity());
  EXPECT_TRUE(differences(*render(bounded), *render(exact)).empty());
}

TEST(DistanceBandRender, HolesUnderAClearShellMatchExactQueries) {
  const nlohmann::json holes = {{"clear", "a"}, {"black", "b"}, {"shell", 0.9}, {"spacing", 3.0}, {"radius", 1.0}};
  world::FabWorld bounded = bunnyWith(kSamples + "/fablets/Holes.ofl", holes);
  world::FabWorld exact = bunnyWith(twin("Holes.ofl", "-distance(attr.voxelCenter) < shell",
                                         "-distance(attr.voxelCenter) + 0.0 * attr.voxelCenter.x < shell"),
                                    holes);
  // A step: the shell is clear whatever the distance within it.
  EXPECT_FLOAT_EQ(exactnessOf(bounded).band, 0.9f);
  EXPECT_NEAR(exactnessOf(bounded).enough, 0.9f, 2e-4f);
  EXPECT_TRUE(differences(*render(bounded), *render(exact)).empty());
}

TEST(DistanceBandRender, ZebraLayerOnDisplacedSpikesMatchesExactQueries) {
  const nlohmann::json spikes = {{"light", "a"}, {"dark", "b"}, {"core", "c"}, {"height", 0.6},
                                 {"period", 2.5},  {"stripe", 2.0}, {"depth", 0.9}};
  world::FabWorld bounded = bunnyWith(kSamples + "/fablets/Spikes.ofl", spikes);
  world::FabWorld exact =
      bunnyWith(twin("Spikes.ofl", "distance(p) > -depth", "distance(p) > -depth + 0.0 * p.x"), spikes);
  EXPECT_FLOAT_EQ(exactnessOf(bounded).band, 0.9f);
  EXPECT_GT(exactnessOf(bounded).enough, 0.89f);
  // Displaced distances are exact to a quarter voxel (displaced_nearest.h),
  // and the search with a band may settle on another micro triangle
  // within that tolerance than the search without. So voxels may differ,
  // but only those whose distance is that near the zebra layer's depth.
  const std::vector<glm::ivec3> differ = differences(*render(bounded), *render(exact));
  expectAllNearTheDepth(bounded, differ, 0.9f, 0.25f * 0.3f);
  EXPECT_LT(differ.size(), std::size_t(5000));  // of about 208,000
}

TEST(DistanceBandRender, NearestVaryingsUnderADepthMatchExactQueries) {
  // The MagicPostcard reads @nearest varyings, but only where
  // abs(distance) <= textureDepth lets them through: its band is the
  // depth, on a back face displaced by up to 1 mm.
  world::FabWorld bounded = test::postcardWorld(2.0);
  world::FabWorld exact = test::postcardWorld(2.0);
  exact.objects[0].fablet->path = twin("MagicPostcard.ofl", "abs(distance(attr.voxelCenter)) <= textureDepth",
                                       "abs(distance(attr.voxelCenter)) <= textureDepth + 0.0 * attr.voxelCenter.x");
  EXPECT_FLOAT_EQ(exactnessOf(bounded).band, 0.3f);
  EXPECT_EQ(exactnessOf(bounded).enough, 0.0f);  // the texture reads uv, which varies within the depth
  EXPECT_EQ(exactnessOf(exact).band, std::numeric_limits<float>::infinity());
  // As with the spikes: voxels may differ only where their distance is
  // within the quarter-voxel tolerance of the depth.
  expectAllNearTheDepth(bounded, differences(*render(bounded), *render(exact)), 0.3f, 0.25f * 0.1f);
}

TEST(DistanceBandRender, AnEarlyReturnBeyondTheDepthRendersAsTheBranch) {
  // The same card, its choice written as an early return deep inside and
  // then a test of the face alone: the same band, the same bytes.
  world::FabWorld branch = test::postcardWorld(2.0);
  world::FabWorld early = test::postcardWorld(2.0);
  early.objects[0].fablet->path =
      twin("MagicPostcard.ofl", "if (face == FRONT && abs(distance(attr.voxelCenter)) <= textureDepth) {",
           "if (abs(distance(attr.voxelCenter)) > textureDepth) { mc.Set(white, 1); return mc; }\n"
           "        if (face == FRONT) {");
  EXPECT_FLOAT_EQ(exactnessOf(early).band, 0.3f);
  EXPECT_EQ(exactnessOf(early).enough, 0.0f);
  EXPECT_TRUE(differences(*render(early), *render(branch)).empty());
}

}  // namespace
}  // namespace openfab::fablet
