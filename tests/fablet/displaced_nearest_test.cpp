// Nearest-surface queries on displaced surfaces (thesis §4.5, §6.1):
// distance() and @nearest read the micro geometry that is voxelized. The
// two-level search (flat patches, then displaced patches from a cache) is
// checked against brute force over every micro triangle, with and without
// a cache small enough to evict, and through whole renders.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/engine/render.h"
#include "core/fablet/displaced_nearest.h"
#include "core/fablet/fablet_runtime.h"
#include "core/geometry/mesh_reader.h"
#include "core/tessellate/displaced_patches.h"
#include "core/world/transform.h"
#include "core/world/world_file.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

using test::runtime;

const std::string kSamples = OPENFAB_SAMPLES;
constexpr double kPi = 3.14159265358979323846;

world::Object fabletObject(world::FabWorld& w, const std::string& mesh, glm::dvec3 size, glm::dvec3 at,
                           const std::filesystem::path& fablet, nlohmann::json uniforms) {
  world::Object o;
  o.name = mesh;
  o.shape = w.addShape(mesh, geometry::readMeshFile(kSamples + "/meshes/" + mesh));
  const glm::dvec3 box = w.shapes[o.shape].mesh->bounds().size();
  o.transform = world::composeTransform(glm::dvec3(size.y / box.y), glm::dvec3(0), at);
  o.fablet = world::FabletBinding{fablet, std::move(uniforms), std::nullopt};
  return o;
}

// Every displaced micro triangle of the surface, for brute force.
std::vector<std::array<glm::vec3, 3>> allMicroTriangles(tessellate::SurfacePhase& phase) {
  std::vector<tessellate::Patch> patches;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
    tessellate::splitTriangle(phase.frames(), t, tessellate::patchEdge(phase), patches);
  tessellate::DisplacedPatches d;
  tessellate::PatternsPerThread patterns;
  tessellate::displacePatches(phase, patches, patterns, d);
  std::vector<std::array<glm::vec3, 3>> out;
  for (std::size_t k = 0; k < patches.size(); ++k)
    for (const auto& t : d.micro[k].triangles)
      out.push_back({glm::vec3(d.position(k, t[0])), glm::vec3(d.position(k, t[1])), glm::vec3(d.position(k, t[2]))});
  return out;
}

float bruteForce(const std::vector<std::array<glm::vec3, 3>>& tris, const glm::vec3& p) {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& t : tris) best = std::min(best, NearestSurface::closestOnTriangle(p, t[0], t[1], t[2]).distance);
  return best;
}

struct Bumpy {
  world::FabWorld world;
  std::unique_ptr<engine::VolumeStage> stage;
};

// The bunny with Bumps (0.8 mm along the normal, 3 mm apart) at 0.4 mm
// voxels: tens of thousands of micro triangles, few enough for brute force.
Bumpy bumpyBunny() {
  Bumpy b{testing::emptyWorld(63.5, 0.4, {50, 50, 50}), nullptr};
  b.world.addObject(fabletObject(b.world, "bunny-closed-6k.obj", {0, 30, 0}, {25, 25, 18}, kSamples + "/fablets/Bumps.ofl",
                                 {{"body", "a"}, {"height", 0.8}, {"period", 3.0}}));
  b.stage = runtime()->makeStage(b.world, b.world.objects[0], {});
  return b;
}

// Voxels to probe, in chunks as the stream prepares them: whole runs along
// x through the bunny at three heights (deep voxels, with long candidate
// lists); then voxels near the surface low down, high up, and low again
// (short lists, so a small cache evicts what the next chunk needs); then
// voxels well outside.
std::vector<std::vector<glm::ivec3>> probeChunks(const std::vector<std::array<glm::vec3, 3>>& tris) {
  std::vector<std::vector<glm::ivec3>> chunks(7);
  for (int c = 0; c < 3; ++c)
    for (int x = 20; x < 105; ++x) chunks[c].push_back({x, 62, 25 + 20 * c});
  std::mt19937 rng(5);
  auto random = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int c = 3; c < 6; ++c)
    while (chunks[c].size() < 100) {
      // The voxel of a random micro triangle's centroid.
      const auto& t = tris[random(0, int(tris.size()) - 1)];
      const glm::ivec3 v(glm::floor((t[0] + t[1] + t[2]) / 3.0f / 0.4f));
      if (c == 4 ? v.z >= 60 : v.z < 30) chunks[c].push_back(v);
    }
  for (int i = 0; i < 200; ++i) chunks[6].push_back({random(0, 125), random(0, 125), random(80, 120)});
  return chunks;
}

// The brute-force distance of every probe.
std::vector<std::vector<float>> bruteForce(const std::vector<std::array<glm::vec3, 3>>& tris,
                                           const std::vector<std::vector<glm::ivec3>>& chunks,
                                           const voxel::VoxelFrame& frame) {
  std::vector<std::vector<float>> expected(chunks.size());
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    expected[c].resize(chunks[c].size());
    tbb::parallel_for(std::size_t(0), chunks[c].size(), [&](std::size_t i) {
      const glm::ivec3& v = chunks[c][i];
      expected[c][i] = bruteForce(tris, glm::vec3(frame.centreMm(v.x, 0), frame.centreMm(v.y, 1), frame.centreMm(v.z, 2)));
    });
  }
  return expected;
}

TEST(DisplacedNearest, MatchesBruteForceOverEveryMicroTriangle) {
  Bumpy b = bumpyBunny();
  tessellate::SurfacePhase& phase = *b.stage->surfacePhase();
  const auto tris = allMicroTriangles(phase);
  ASSERT_GT(tris.size(), 20000u);
  const voxel::VoxelFrame frame = engine::frameOf(b.world.printer);
  const std::vector<std::vector<glm::ivec3>> chunks = probeChunks(tris);
  const std::vector<std::vector<float>> expected = bruteForce(tris, chunks, frame);
  const float tolerance = 0.25f * 0.4f;  // a quarter of the voxel
  std::vector<float> first;
  std::uint64_t displaced = 0;
  // The normal cache, one that evicts everything, a distance band of
  // 1.2 mm (voxels farther than it may get any point farther than it), and
  // that band with a first step of 0.6 mm (voxels nearer than it may get
  // any point that near).
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const struct {
    std::size_t cacheBytes;
    Exactness exactness;
  } cases[] = {{std::size_t(128) << 20, {}}, {0, {}}, {std::size_t(128) << 20, {1.2f, 0}}, {std::size_t(128) << 20, {1.2f, 0.6f}}};
  for (const auto& [cacheBytes, exactness] : cases) {
    const auto [band, enough] = exactness;
    SCOPED_TRACE(std::to_string(cacheBytes) + " bytes, band " + std::to_string(band) + ", enough " + std::to_string(enough));
    DisplacedNearest nearest(phase, frame, cacheBytes, exactness);
    std::vector<float> got;
    int far = 0, beyond = 0;
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      nearest.prepare(chunks[c]);
      for (std::size_t i = 0; i < chunks[c].size(); ++i) {
        const glm::ivec3& v = chunks[c][i];
        const glm::vec3 p(frame.centreMm(v.x, 0), frame.centreMm(v.y, 1), frame.centreMm(v.z, 2));
        const float e = expected[c][i];
        const NearestPoint hit = nearest.query(v);
        got.push_back(hit.distance);
        far += e > 5;
        if (hit.distance > band) {
          ASSERT_GT(e, band - tolerance) << "voxel " << v.x << "," << v.y << "," << v.z;
          ++beyond;
          continue;
        }
        if (hit.distance < enough) {
          ASSERT_GE(hit.distance, e - 1e-4f * (1 + e)) << "voxel " << v.x << "," << v.y << "," << v.z;
          ASSERT_NEAR(glm::length(hit.point - p), hit.distance, 1e-3f * (1 + e));
          continue;
        }
        ASSERT_GE(hit.distance, e - 1e-4f * (1 + e)) << "voxel " << v.x << "," << v.y << "," << v.z;
        ASSERT_LE(hit.distance, e + tolerance + 1e-4f * (1 + e)) << "voxel " << v.x << "," << v.y << "," << v.z;
        ASSERT_NEAR(glm::length(hit.point - p), hit.distance, 1e-3f * (1 + e));
      }
    }
    EXPECT_GT(far, 30);  // the check covers points far from the surface
    if (cacheBytes == 0) {
      EXPECT_GT(nearest.patchesDisplaced(), displaced);  // evicted and displaced again
      EXPECT_EQ(got, first);                             // which changes nothing
    }
    if (band < kInf) {
      EXPECT_GT(beyond, far);  // the deep and far voxels are beyond it
      if (enough == 0) {
        EXPECT_LT(nearest.patchesDisplaced(), displaced);  // and need fewer patches displaced
      }
    }
    first = got;
    displaced = nearest.patchesDisplaced();
  }
}

// The bumpy bunny at 240 mm, 0.4 mm voxels, and its base surface's box.
struct TallBumpy {
  world::FabWorld world = testing::emptyWorld(63.5, 0.4, {300, 300, 300});
  std::unique_ptr<engine::VolumeStage> stage;
  geometry::Box3 box;
  TallBumpy() {
    world.addObject(fabletObject(world, "bunny-closed-6k.obj", {0, 240, 0}, {150, 150, 100},
                                 kSamples + "/fablets/Bumps.ofl", {{"body", "a"}, {"height", 0.8}, {"period", 3.0}}));
    stage = runtime()->makeStage(world, world.objects[0], {});
    const tessellate::SurfacePhase& phase = *stage->surfacePhase();
    for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
      for (int c = 0; c < 3; ++c) box.extend(phase.frames().corner(t, c));
  }
};

TEST(DisplacedNearest, WithADistanceBandOnlyPatchesNearThePreparedHeightsAreHeld) {
  // A band of 1.2 mm, the 3.2 mm cells and the 1.4 mm bound reach 11 mm up
  // and down from what is prepared.
  TallBumpy bunny;
  tessellate::SurfacePhase& phase = *bunny.stage->surfacePhase();
  const voxel::VoxelFrame frame = engine::frameOf(bunny.world.printer);
  const geometry::Box3& box = bunny.box;
  std::vector<tessellate::Patch> patches;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
    tessellate::splitTriangle(phase.frames(), t, tessellate::patchEdge(phase), patches);
  // Voxels at the base surface's vertices within a layer of two heights,
  // low and high: all within the band of the displaced surface.
  auto near = [&](double height) {
    std::vector<glm::ivec3> voxels;
    const double z = box.lo.z + height * box.size().z;
    for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
      for (int c = 0; c < 3; ++c) {
        const glm::dvec3 p = phase.frames().corner(t, c);
        if (std::abs(p.z - z) < 0.4) voxels.push_back(glm::ivec3(glm::floor(p / 0.4)));
      }
    return voxels;
  };
  const std::vector<glm::ivec3> low = near(0.3), high = near(0.7);
  ASSERT_GT(low.size(), 20u);
  ASSERT_GT(high.size(), 20u);
  auto distances = [&](DisplacedNearest& nearest, const std::vector<glm::ivec3>& voxels) {
    std::vector<float> d;
    for (const glm::ivec3& v : voxels) d.push_back(nearest.query(v).distance);
    return d;
  };

  DisplacedNearest everything(phase, frame);
  everything.prepare(low);
  EXPECT_EQ(everything.patchesHeld(), patches.size());

  DisplacedNearest banded(phase, frame, DisplacedNearest::kDefaultCacheBytes, {1.2f, 0});
  banded.prepare(low);
  const std::size_t heldLow = banded.patchesHeld();
  EXPECT_GT(heldLow, 0u);
  EXPECT_LT(heldLow, patches.size() / 2);
  const std::vector<float> lowFirst = distances(banded, low);
  banded.prepare(high);  // the window climbs
  EXPECT_LT(banded.patchesHeld(), patches.size() / 2);
  const std::vector<float> highAfterLow = distances(banded, high);
  // What a row gets does not depend on where the window was before.
  DisplacedNearest fresh(phase, frame, DisplacedNearest::kDefaultCacheBytes, {1.2f, 0});
  fresh.prepare(high);
  EXPECT_EQ(distances(fresh, high), highAfterLow);
  fresh.prepare(low);  // and back down
  EXPECT_EQ(distances(fresh, low), lowFirst);
  EXPECT_EQ(fresh.patchesHeld(), heldLow);
  int within = 0;
  for (float d : lowFirst) within += d <= 1.2f;
  EXPECT_GT(within, int(low.size()) / 2);  // answered, not beyond the band
}

TEST(DisplacedNearest, SaysWhenTheReliefWithinReachOfALayerOutgrowsTheCache) {
  // With a 1.2 mm band one layer reaches the ring of patches around it,
  // some megabytes; none above the bunny.
  TallBumpy bunny;
  tessellate::SurfacePhase& phase = *bunny.stage->surfacePhase();
  const voxel::VoxelFrame frame = engine::frameOf(bunny.world.printer);
  const geometry::Box3& box = bunny.box;
  const auto layerAt = [](double z) { return std::int32_t(std::floor(z / 0.4)); };
  const std::int32_t middle = layerAt(box.lo.z + 0.5 * box.size().z), above = layerAt(box.hi.z + 20);
  std::vector<glm::ivec3> voxels;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
    if (const glm::dvec3 p = phase.frames().corner(t, 0); layerAt(p.z) == middle)
      voxels.push_back(glm::ivec3(glm::floor(p / 0.4)));
  ASSERT_GT(voxels.size(), 10u);

  const std::size_t small = std::size_t(64) << 10;
  DisplacedNearest tight(phase, frame, small, {1.2f, 0});
  EXPECT_FALSE(tight.layerOutgrowsCache(middle, middle));  // nothing displaced yet: no size to go by
  tight.prepare(voxels);
  EXPECT_TRUE(tight.layerOutgrowsCache(middle, middle));
  EXPECT_TRUE(tight.layerOutgrowsCache(middle, above));  // one layer of the range is enough
  EXPECT_FALSE(tight.layerOutgrowsCache(above, above + 10));
  DisplacedNearest roomy(phase, frame, DisplacedNearest::kDefaultCacheBytes, {1.2f, 0});
  roomy.prepare(voxels);
  EXPECT_FALSE(roomy.layerOutgrowsCache(middle, middle));
  // Exact queries everywhere reach the whole surface from every layer;
  // the stage goes row by row for them whatever this says.
  DisplacedNearest exact(phase, frame, small);
  exact.prepare(voxels);
  EXPECT_FALSE(exact.layerOutgrowsCache(middle, middle));
}

TEST(DisplacedNearest, FlatTrianglesAreSearchedAsThemselves) {
  // Bumps on the bunny's upper half only: triangles whose whole one-ring
  // lies below the cut have bound 0 and are searched as their flat
  // triangle, not as micro triangles; the answers still match brute force
  // over every micro triangle.
  const auto path = test::writeFablet("UpperBumps.ofl",
                                      "fablet UpperBumps { @uniform { Material body; }\n"
                                      "@Surface(@varying { SurfaceAttributes attr }) {\n"
                                      "  float3 p = attr.position;\n"
                                      "  if (p.z < 24.0) { return float3(0.0); }\n"
                                      "  return attr.n * (0.8 * max(sin(2.1 * p.x) * sin(2.1 * p.y) * sin(2.1 * p.z), 0.0)); }\n"
                                      "@Volume(@varying { VolumeAttributes attr }) {\n"
                                      "  MaterialComposition mc; mc.Set(body, 1); return mc; } }\n");
  world::FabWorld w = testing::emptyWorld(63.5, 0.4, {50, 50, 50});
  w.addObject(fabletObject(w, "bunny-closed-6k.obj", {0, 30, 0}, {25, 25, 18}, path, {{"body", "a"}}));
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  tessellate::SurfacePhase& phase = *stage->surfacePhase();
  int flat = 0;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t) flat += phase.triangleBound(t) == 0;
  ASSERT_GT(flat, 1000);
  ASSERT_LT(flat, int(phase.frames().triangleCount()) - 1000);
  const auto tris = allMicroTriangles(phase);
  const voxel::VoxelFrame frame = engine::frameOf(w.printer);
  const std::vector<std::vector<glm::ivec3>> chunks = probeChunks(tris);
  const std::vector<std::vector<float>> expected = bruteForce(tris, chunks, frame);
  DisplacedNearest nearest(phase, frame);
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    nearest.prepare(chunks[c]);
    for (std::size_t i = 0; i < chunks[c].size(); ++i) {
      const glm::ivec3& v = chunks[c][i];
      const float e = expected[c][i], d = nearest.query(v).distance;
      ASSERT_GE(d, e - 1e-4f * (1 + e)) << "voxel " << v.x << "," << v.y << "," << v.z;
      ASSERT_LE(d, e + 0.25f * 0.4f + 1e-4f * (1 + e)) << "voxel " << v.x << "," << v.y << "," << v.z;
    }
  }
}

TEST(DisplacedNearest, NamesTheBasePointUnderTheHit) {
  // A sphere offset 2 mm along its normals: the nearest displaced point of
  // any voxel lies along the base point's normal, 2 mm out, so the base
  // triangle and weights a hit resolves to must be that base point.
  world::FabWorld w = testing::emptyWorld(63.5, 0.4, {40, 40, 40});
  w.addObject(fabletObject(w, "icosphere.obj", {0, 16, 0}, {20, 20, 20}, kSamples + "/fablets/Offset.ofl",
                           {{"body", "a"}, {"amount", 2.0}}));
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  tessellate::SurfacePhase& phase = *stage->surfacePhase();
  const voxel::VoxelFrame frame = engine::frameOf(w.printer);
  DisplacedNearest nearest(phase, frame);
  std::vector<glm::ivec3> voxels;
  for (int z = 20; z < 80; z += 7)
    for (int x = 10; x < 90; ++x) voxels.push_back({x, 47, z});
  nearest.prepare(voxels);
  double worst = 0;
  for (const glm::ivec3& v : voxels) {
    const NearestPoint hit = nearest.query(v);
    const tessellate::SurfacePoint base{hit.triangle, glm::dvec3(hit.weights)};
    const glm::dvec3 expected = phase.frames().position(base) + 2.0 * glm::dvec3(phase.frames().normal(base));
    worst = std::max(worst, glm::length(expected - glm::dvec3(hit.point)));
  }
  // Micro triangles are chords of the offset surface: a few microns off.
  EXPECT_LT(worst, 0.02);
}

TEST(DisplacedNearest, DistanceLayersFollowTheDisplacedSurface) {
  // A 1 mm shell by distance() on a sphere of radius 10 grown 2 mm by its
  // fablet: the shell is the analytic one between radii 11 and 12. Measured
  // from the base sphere it would be the band between 9 and 11.
  const auto path = test::writeFablet("OffsetShell.ofl",
                                      "fablet OffsetShell { @uniform { Material shell; Material core; float amount; }\n"
                                      "@Surface(@varying { SurfaceAttributes attr }) { return attr.n * amount; }\n"
                                      "@Volume(@varying { VolumeAttributes attr }) { MaterialComposition mc;\n"
                                      "  mc.Set(distance(attr.voxelCenter) > -1.0 ? shell : core, 1); return mc; } }\n");
  world::FabWorld w = testing::emptyWorld(150, 25.4 / 150, {40, 40, 40});
  w.addObject(fabletObject(w, "icosphere.obj", {0, 20, 0}, {20, 20, 20}, path,
                           {{"shell", "a"}, {"core", "b"}, {"amount", 2.0}}));
  const test::Rendered r = test::renderThreshold(w);
  const double voxel = testing::voxelVolumeMm3(w.printer);
  const double shell = r.sink->count(w.printer.slotOf(1)) * voxel, core = r.sink->count(w.printer.slotOf(2)) * voxel;
  const double analyticShell = 4.0 / 3.0 * kPi * (std::pow(12.0, 3) - std::pow(11.0, 3));
  const double analyticCore = 4.0 / 3.0 * kPi * std::pow(11.0, 3);
  EXPECT_NEAR(shell, analyticShell, 0.02 * analyticShell);
  EXPECT_NEAR(core, analyticCore, 0.01 * analyticCore);
}

world::FabWorld spikyBunny() {
  world::FabWorld w = testing::emptyWorld(100, 0.254, {50, 50, 50});
  w.addObject(fabletObject(w, "bunny-closed-6k.obj", {0, 30, 0}, {25, 25, 18}, kSamples + "/fablets/Spikes.ofl",
                           {{"light", "a"}, {"dark", "b"}, {"core", "a"}, {"height", 0.8}, {"period", 2.0},
                            {"stripe", 3.0}, {"depth", 0.8}}));
  return w;
}

TEST(DisplacedNearest, RendersTheSameBytesOnOneThreadAndOnMany) {
  const world::FabWorld w = spikyBunny();
  const auto one = test::render(w, 1, "floyd-steinberg");
  const auto many = test::render(w, 4, "floyd-steinberg");
  ASSERT_EQ(one->layers().size(), many->layers().size());
  EXPECT_GT(one->count(w.printer.slotOf(2)), 1000);
  for (const auto& [layer, slots] : one->layers()) ASSERT_EQ(slots, many->layers().at(layer)) << "layer " << layer;
}

// The slice preview's order: a layer, one far below it, the one above that,
// then a range up through the first. The stages keep their caches between
// ranges (cells rebuilt below, patches reused; exact queries go through
// their rows the other way on every other range), and each range's bytes
// must be those of a render of that range alone.
void expectSessionRangesAsAlone(const world::FabWorld& w, int minLayers) {
  engine::RenderOptions options;
  options.dither = "floyd-steinberg";
  options.stages = runtime()->stageFactory();
  engine::PrintSession session(w, options);
  const int n = session.layerCount();
  ASSERT_GT(n, minLayers);
  const std::pair<int, int> ranges[] = {{n / 2, n / 2}, {n / 5, n / 5}, {n / 5 + 1, n / 5 + 1}, {n / 5 + 2, n / 2 + 3}};
  for (const auto& range : ranges) {
    testing::MemorySink inSession, alone;
    session.render(range, inSession);
    engine::RenderOptions one = options;
    one.layers = range;
    engine::render(w, one, alone);
    ASSERT_EQ(inSession.layers().size(), std::size_t(range.second - range.first + 1));
    EXPECT_EQ(inSession.layers(), alone.layers()) << "layers " << range.first << ".." << range.second;
  }
}

TEST(DisplacedNearest, APrintSessionRendersEachRangeAsTheSameRangeAlone) {
  expectSessionRangesAsAlone(spikyBunny(), 60);  // queries within a distance band
}

TEST(DisplacedNearest, APrintSessionRendersEachRangeOfExactQueriesAsTheSameRangeAlone) {
  // The MagicPostcard reads @nearest uv and face at every voxel: exact
  // queries, row by row through each range's layers. A 20 mm card at
  // 100 DPI and 0.127 mm layers: 79 x 79 voxels a layer, 20 layers.
  world::FabWorld w = world::loadFabWorld(kSamples + "/magic-postcard.fab");
  w.printer.dpiX = w.printer.dpiY = 100;
  w.printer.layerThicknessMm = 0.127;
  w.objects.at(0).transform = world::composeTransform({20, 20, 1.5}, glm::dvec3(0), {70, 70, 1});
  expectSessionRangesAsAlone(w, 15);
}

}  // namespace
}  // namespace openfab::fablet
