// The surface phase displaces the geometry that gets voxelized (thesis
// §4.3, §6.1): displaced spheres keep their analytic volume and stay
// closed, bounds contain every displacement, and displaced objects obey
// priorities (the insect in amber, thesis Fig. 7-2).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <tuple>

#include <glm/geometric.hpp>

#include "core/common/error.h"
#include "core/engine/displaced_surface.h"
#include "core/engine/placed_object.h"
#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/geometry/mesh_reader.h"
#include "core/tessellate/displaced_patches.h"
#include "core/tessellate/micro_patch.h"
#include "core/world/shape_attributes.h"
#include "core/world/transform.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

using test::Rendered;
using test::runtime;

const std::string kSamples = OPENFAB_SAMPLES;
constexpr double kPi = 3.14159265358979323846;

world::Object fabletObject(world::FabWorld& w, const std::string& name, const std::string& mesh, double scale,
                           glm::dvec3 at, const std::string& fablet, nlohmann::json uniforms) {
  world::Object o;
  o.name = name;
  o.shape = w.addShape(name, geometry::readMeshFile(kSamples + "/meshes/" + mesh));
  o.transform = world::composeTransform(glm::dvec3(scale), glm::dvec3(0), at);
  o.fablet = world::FabletBinding{kSamples + "/fablets/" + fablet, std::move(uniforms), std::nullopt};
  return o;
}

// The unit icosphere at radius 10 mm, offset along its normals.
world::FabWorld offsetSphere(double amount, std::optional<double> userBound = std::nullopt) {
  world::FabWorld w = testing::emptyWorld(150, 25.4 / 150, {40, 40, 40});
  world::Object o = fabletObject(w, "ball", "icosphere.obj", 10, {20, 20, 20}, "Offset.ofl",
                                 {{"body", "a"}, {"amount", amount}});
  o.fablet->displacementBoundMm = userBound;
  w.addObject(o);
  return w;
}

// The micro vertices of every patch of the surface, each patch's own (a
// vertex on a patch edge is in both patches), as the stream makes them.
std::vector<tessellate::SurfacePoint> everyMicroPoint(const tessellate::SurfacePhase& phase) {
  std::vector<tessellate::Patch> patches;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
    tessellate::splitTriangle(phase.frames(), t, tessellate::patchEdge(phase), patches);
  std::vector<tessellate::SurfacePoint> points;
  tessellate::MicroPatterns patterns;
  tessellate::MicroPatch micro;
  for (const auto& p : patches) {
    tessellate::tessellatePatch(phase.frames(), p, phase.microEdge(), patterns, micro);
    points.insert(points.end(), micro.points.begin(), micro.points.end());
  }
  return points;
}

// The message of the InputError `run` throws ("no error" if none).
template <class F>
std::string errorOf(F run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Displacement, OffsetSphereKeepsTheAnalyticVolumeAndStaysClosed) {
  for (double amount : {2.0, -3.0, 0.4}) {
    SCOPED_TRACE(amount);
    const world::FabWorld w = offsetSphere(amount);
    const Rendered r = test::renderThreshold(w);
    EXPECT_EQ(r.stats.openRows, 0);  // no crack let a row cross the surface an odd number of times
    const double volume = r.sink->count(1) * testing::voxelVolumeMm3(w.printer);
    const double analytic = 4.0 / 3.0 * kPi * std::pow(10.0 + amount, 3);
    EXPECT_NEAR(volume, analytic, 0.01 * analytic);
    // The slices end where the displaced sphere does.
    const double top = 20 + 10 + amount;
    EXPECT_NEAR(r.sink->info().layerCount * w.printer.layerThicknessMm, top, w.printer.layerThicknessMm);
  }
}

TEST(Displacement, LargeTrianglesSplitAsTheStreamClimbsStayClosed) {
  // A 20 mm cube of 12 triangles: each face is split into about a hundred
  // patches, a piece at a time as the stream reaches it. Bands of a few
  // layers (a small budget) and of many must give the same closed solid.
  world::FabWorld w = testing::emptyWorld(150, 25.4 / 150, {40, 40, 40});
  w.addObject(fabletObject(w, "cube", "cube.obj", 20, {10, 10, 10}, "Offset.ofl", {{"body", "a"}, {"amount", 0.5}}));
  const Rendered wide = test::renderThreshold(w);
  const Rendered narrow = test::renderThreshold(w, std::size_t(24) << 20);
  EXPECT_EQ(wide.stats.openRows, 0);
  EXPECT_EQ(narrow.stats.openRows, 0);
  EXPECT_EQ(narrow.sink->layers(), wide.sink->layers());
  // Offset along the averaged normals, the faces move out by up to 0.5 mm.
  const double volume = wide.sink->count(1) * testing::voxelVolumeMm3(w.printer);
  EXPECT_GT(volume, 20.0 * 20 * 20 * 1.02);
  EXPECT_LT(volume, 21.0 * 21 * 21);
}

TEST(Displacement, ASmallerUserBoundWinsAndHoldsTheSurfaceToIt) {
  const world::FabWorld w = offsetSphere(2.0, 0.5);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  ASSERT_TRUE(stage->surfacePhase());
  EXPECT_DOUBLE_EQ(stage->surfacePhase()->bound(), 0.5);
  const Rendered r = test::renderThreshold(w);
  const double volume = r.sink->count(1) * testing::voxelVolumeMm3(w.printer);
  const double analytic = 4.0 / 3.0 * kPi * std::pow(10.5, 3);
  EXPECT_NEAR(volume, analytic, 0.01 * analytic);
  // Every micro vertex wanted 2 mm, and each is counted once, though the
  // flat top's patches, reached by the bound 1 mm before their triangles,
  // are displaced twice.
  EXPECT_EQ(r.stats.clampedDisplacements, static_cast<std::int64_t>(everyMicroPoint(*stage->surfacePhase()).size()));
  EXPECT_EQ(test::renderThreshold(offsetSphere(2.0)).stats.clampedDisplacements, 0);
}

TEST(Displacement, PatchesTheBoundReachesLongBeforeTheirTrianglesAreNotHeldMeanwhile) {
  // A horizontal 30 mm square (an open surface: only the displaced stream
  // is asked for) with bumps of at most 0.21 mm at its height, while the
  // bound is their full 2 mm: the stream reaches its patches 15 layers
  // before their micro triangles cut any layer.
  world::FabWorld w = testing::emptyWorld(200, 0.127, {40, 40, 20});
  geometry::TriangleMesh square;
  const double z = 6.05;  // bumps of 2 * sin(2 pi z / 3) mm at most
  square.positions = {{5, 5, z}, {35, 5, z}, {35, 35, z}, {5, 35, z}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  world::Object o;
  o.name = "square";
  o.shape = w.addShape("square", square);
  o.fablet = world::FabletBinding{kSamples + "/fablets/Bumps.ofl", {{"body", "a"}, {"height", 2.0}, {"period", 3.0}},
                                  std::nullopt};
  w.addObject(o);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  tessellate::SurfacePhase* phase = stage->surfacePhase();
  ASSERT_TRUE(phase);
  ASSERT_GT(phase->bound(), 1.9);
  const voxel::VoxelFrame frame = engine::frameOf(w.printer);
  engine::DisplacedSurface surface(*phase, frame);
  const int reachLo = static_cast<int>(std::floor((z - phase->bound()) / 0.127));
  int firstCut = -1;
  std::vector<std::size_t> held;  // micro geometry held at each layer, from reachLo
  std::size_t triangles = 0;
  for (int layer = reachLo - 2; layer < static_cast<int>((z + phase->bound()) / 0.127) + 2; ++layer) {
    const auto& pieces = surface.trianglesFor(layer, layer);
    if (!pieces.empty() && firstCut < 0) firstCut = layer;
    for (const voxel::FixedMesh* m : pieces) triangles += m->size();
    held.push_back(surface.microBytes());
    surface.finishBand(layer);
  }
  ASSERT_GT(triangles, 10000u);  // the bumps cut layers all over the square
  ASSERT_GT(firstCut, reachLo + 12);
  // Bumps this low cut at most 3 layers, so a patch may be held at most 3
  // layers before its triangles cut one; below that nothing is held.
  for (int layer = reachLo - 2; layer < firstCut - 3; ++layer)
    EXPECT_EQ(held[layer - (reachLo - 2)], 0u) << "layer " << layer << ", the first cut is " << firstCut;
}

TEST(Displacement, TheIntervalBoundContainsEverySampledDisplacement) {
  world::FabWorld w = testing::emptyWorld(200, 0.127, {80, 80, 80});
  world::Object bunny = fabletObject(w, "bunny", "bunny-closed-6k.obj", 1, {0, 0, 0}, "Bumps.ofl",
                                     {{"body", "a"}, {"height", 0.8}, {"period", 3.0}});
  const auto box = w.shapes[bunny.shape].mesh->bounds();
  bunny.transform = world::composeTransform(glm::dvec3(40.0 / box.size().y), glm::dvec3(0), {40, 40, 10});
  w.addObject(bunny);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  tessellate::SurfacePhase* phase = stage->surfacePhase();
  ASSERT_TRUE(phase);
  const double bound = phase->bound();
  const std::vector<tessellate::SurfacePoint> points = everyMicroPoint(*phase);
  std::vector<glm::dvec3> d(points.size());
  phase->displace(points, d);
  double largest = 0;
  for (const auto& v : d) largest = std::max(largest, glm::length(v));
  EXPECT_GT(points.size(), 100000u);
  EXPECT_GE(bound, largest);
  EXPECT_GT(largest, 0.75);  // the bumps reach nearly their full height somewhere
  // Sound but not loose: the normal's components are bounded separately.
  EXPECT_LE(bound, 0.8 * std::sqrt(3.0) * 1.01);
  // Each displacement lies in the motion box of the triangle that names
  // its point, axis by axis.
  int outside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const geometry::Box3 m = phase->triangleMotion(points[i].triangle);
    for (int a = 0; a < 3; ++a) outside += d[i][a] < m.lo[a] || d[i][a] > m.hi[a];
  }
  EXPECT_EQ(outside, 0);
}

TEST(Displacement, AnUnboundableSurfaceNeedsTheUsersBound) {
  const auto path = test::writeFablet("Noisy.ofl", "fablet Noisy { @uniform { Material a; }\n"
                         "@Surface(@varying { SurfaceAttributes attr }) { return attr.n * fbm(attr.position, 3, 2.0, 0.5); }\n"
                         "@Volume(@varying { VolumeAttributes attr }) { MaterialComposition mc; mc.Set(a, 1); return mc; } }\n");
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  world::Object o = fabletObject(w, "ball", "icosphere.obj", 10, {20, 20, 20}, "Offset.ofl", {{"a", "a"}});
  o.fablet->path = path;
  w.addObject(o);
  const std::string what = errorOf([&] { runtime()->makeStage(w, w.objects[0], {}); });
  EXPECT_NE(what.find("object 'ball'"), std::string::npos) << what;
  EXPECT_NE(what.find("fbm()"), std::string::npos) << what;
  EXPECT_NE(what.find("\"displacement_bound\""), std::string::npos) << what;
  w.objects[0].fablet->displacementBoundMm = 1.0;
  EXPECT_DOUBLE_EQ(runtime()->makeStage(w, w.objects[0], {})->surfacePhase()->bound(), 1.0);
}

TEST(Displacement, ANonFiniteDisplacementIsAnErrorNamingTheObject) {
  const auto path = test::writeFablet("Inf.ofl",
                                      "fablet Inf { @uniform { Material a; float zero; }\n"
                                      "@Surface(@varying { SurfaceAttributes attr }) { return attr.n / zero; }\n"
                                      "@Volume(@varying { VolumeAttributes attr }) { MaterialComposition mc; mc.Set(a, 1); return mc; } }\n");
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  world::Object o = fabletObject(w, "ball", "icosphere.obj", 10, {20, 20, 20}, "Offset.ofl", {{"a", "a"}, {"zero", 0.0}});
  o.fablet->path = path;
  o.fablet->displacementBoundMm = 1.0;
  w.addObject(o);
  const std::string what = errorOf([&] { test::renderThreshold(w); });
  EXPECT_NE(what.find("object 'ball'"), std::string::npos) << what;
  EXPECT_NE(what.find("not a finite number"), std::string::npos) << what;
}

TEST(Displacement, ADisplacedSurfaceMayNotLeaveTheBuildVolume) {
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  w.addObject(fabletObject(w, "ball", "icosphere.obj", 10, {20, 20, 10.5}, "Offset.ofl",
                           {{"body", "a"}, {"amount", 1.0}}));
  const std::string what = errorOf([&] { test::renderThreshold(w); });
  EXPECT_NE(what.find("object 'ball'"), std::string::npos) << what;
  // The ball's lowest point, at 10.5 - 10 - 1 mm.
  EXPECT_NE(what.find("leaves the build volume along z by 0.5 mm"), std::string::npos) << what;
}

TEST(Displacement, SupportFillsExactlyBelowTheDisplacedSurface) {
  // A ball above the plate, grown 2 mm by its fablet: every empty voxel
  // below the highest material of its column is support, nothing else is,
  // and columns only the displaced surface covers get support too.
  world::FabWorld w = testing::emptyWorld(100, 0.254, {40, 40, 40});
  w.printer.supportMaterialId = 3;
  w.addObject(fabletObject(w, "ball", "icosphere.obj", 8, {20, 20, 15}, "Offset.ofl",
                           {{"body", "a"}, {"amount", 2.0}}));
  engine::RenderOptions options;
  options.dither = "threshold";
  options.support = true;
  options.stages = runtime()->stageFactory();
  testing::MemorySink sink;
  engine::render(w, options, sink);
  const int support = w.printer.slotOf(3), body = w.printer.slotOf(1);
  int columns = 0, wrong = 0, beyondBase = 0, stray = 0;
  for (int j = 0; j < sink.info().height; ++j)
    for (int i = 0; i < sink.info().width; ++i) {
      const int col = i + sink.info().originVoxel[0], row = j + sink.info().originVoxel[1];
      int top = -1;
      for (const auto& [layer, slots] : sink.layers())
        if (sink.at(col, row, layer) == body) top = std::max(top, layer);
      if (top < 0) {
        // The depth map records surface crossings: a column that grazes
        // the surface at the silhouette without holding a voxel centre
        // inside still gets support below the crossing.
        bool any = false;
        for (const auto& [layer, slots] : sink.layers()) any |= sink.at(col, row, layer) != 0;
        stray += any;
        continue;
      }
      ++columns;
      const double x = (col + 0.5) * 0.254 - 20, y = (row + 0.5) * 0.254 - 20;
      beyondBase += x * x + y * y > 8.2 * 8.2;  // outside the undisplaced ball's footprint
      for (const auto& [layer, slots] : sink.layers()) {
        const int s = sink.at(col, row, layer);
        wrong += layer < top ? (s != body && s != support) : layer > top && s != 0;
      }
    }
  EXPECT_GT(columns, 3000);
  EXPECT_GT(beyondBase, 1000);
  EXPECT_EQ(wrong, 0);
  EXPECT_LE(stray, columns / 50);
  EXPECT_GT(sink.count(support), 10000);
}

// The insect in amber (thesis Fig. 7-2): a displaced insect of higher
// priority inside a block of amber.
world::FabWorld amber(bool withInsect, bool withAmber) {
  world::FabWorld w = testing::emptyWorld(100, 0.254, {60, 60, 40});
  if (withInsect) {
    world::Object insect = fabletObject(w, "insect", "articulated-butterfly.stl", 1, {0, 0, 0}, "Bumps.ofl",
                                        {{"body", "b"}, {"height", 0.6}, {"period", 2.5}});
    // Fit the butterfly to 30 mm across, centred in the amber.
    const auto box = w.shapes[insect.shape].mesh->bounds();
    const double s = 30.0 / std::max(box.size().x, box.size().y);
    insect.transform = world::composeTransform(glm::dvec3(s), glm::dvec3(0), glm::dvec3(30, 30, 12) - s * 0.5 * (box.lo + box.hi));
    insect.priority = 1;
    w.addObject(insect);
  }
  if (withAmber) testing::addObject(w, "amber", testing::boxMesh({10, 10, 0}, {50, 50, 24}), 1);
  return w;
}

// The voxel bounds of a box, as placement makes them.
std::tuple<int, int, int, int, int, int> voxelBounds(const geometry::Box3& box, const world::FabWorld& w) {
  engine::PlacedObject p;
  p.setBounds(box, engine::frameOf(w.printer), w.printer);
  const engine::VoxelBounds& b = p.bounds;
  return {b.colLo, b.colHi, b.rowLo, b.rowHi, b.layerLo, b.layerHi};
}

// A MagicPostcard whose back relief reaches its bound all over the border
// and touches the build plate.
world::FabWorld postcardOnThePlate() { return test::postcardWorld(1.5); }

// Counts the micro vertices a surface phase displaces.
class CountingPhase final : public tessellate::SurfacePhase {
 public:
  explicit CountingPhase(tessellate::SurfacePhase& phase) : phase_(phase) {}
  const tessellate::SurfaceFrames& frames() const override { return phase_.frames(); }
  double bound() const override { return phase_.bound(); }
  double triangleBound(std::uint32_t t) const override { return phase_.triangleBound(t); }
  geometry::Box3 triangleMotion(std::uint32_t t) const override { return phase_.triangleMotion(t); }
  double microEdge() const override { return phase_.microEdge(); }
  void displace(std::span<const tessellate::SurfacePoint> points, std::span<glm::dvec3> out) override {
    displaced += points.size();
    phase_.displace(points, out);
  }
  std::size_t displaced = 0;

 private:
  tessellate::SurfacePhase& phase_;
};

TEST(Displacement, TheDisplacedBoxHasTheVoxelsOfAllTheMicroGeometry) {
  // The postcard on the plate and a bumpy sphere: the box pass skips
  // patches that cannot move a face across a voxel centre, yet its voxel
  // bounds are those of every displaced micro triangle.
  const world::FabWorld card = postcardOnThePlate();
  world::FabWorld bumpy = testing::emptyWorld(150, 25.4 / 150, {40, 40, 40});
  bumpy.addObject(fabletObject(bumpy, "ball", "icosphere.obj", 10, {20, 20, 20}, "Bumps.ofl",
                               {{"body", "a"}, {"height", 0.6}, {"period", 3.0}}));
  for (const world::FabWorld* w : {&card, static_cast<const world::FabWorld*>(&bumpy)}) {
    const auto placed = engine::placeObjects(*w, engine::frameOf(w->printer), runtime()->stageFactory());
    ASSERT_EQ(placed.size(), 1u);
    ASSERT_TRUE(placed[0].displaced);
    geometry::Box3 all;
    placed[0].displaced->forEachTriangleFromAbove([](const geometry::Box3&) { return true; },
                                                 [&](engine::DisplacedSurface::TriangleBatch batch) {
                                                   for (const auto& t : batch)
                                                     for (const auto& p : t) all.extend(p);
                                                 });
    EXPECT_EQ(voxelBounds(placed[0].box, *w), voxelBounds(all, *w)) << w->objects[0].name;
  }
  EXPECT_NEAR(engine::placeObjects(card, engine::frameOf(card.printer), runtime()->stageFactory())[0].box.lo.z, 0.0, 1e-6);
}

TEST(Displacement, APartOnThePlateByItsWholeBoundIsNotDisplacedAllOverToFindItsBox) {
  // The postcard's border reaches the plate by exactly the bound, which
  // the interval kernel infers with a millionth of slack: every patch of
  // the back face can reach that far below the plate, yet only those near
  // the box's faces need displacing to find it.
  const world::FabWorld card = postcardOnThePlate();
  auto stage = runtime()->makeStage(card, card.objects[0], {});
  CountingPhase counting(*stage->surfacePhase());
  const std::size_t all = everyMicroPoint(counting).size();
  // The back face moves down by up to its 1 mm, never sideways or up.
  int back = 0;
  for (std::uint32_t t = 0; t < counting.frames().triangleCount(); ++t) {
    if (counting.frames().corner(t, 0).z != 1.0 || counting.frames().corner(t, 1).z != 1.0 ||
        counting.frames().corner(t, 2).z != 1.0)
      continue;
    ++back;
    const geometry::Box3 m = counting.triangleMotion(t);
    EXPECT_NEAR(m.lo.z, -1.0, 1e-5);
    EXPECT_LE(m.hi.z, 1e-5);
    for (int a = 0; a < 2; ++a) EXPECT_LE(std::max(-m.lo[a], m.hi[a]), 1e-5);
  }
  EXPECT_EQ(back, 2);
  geometry::Box3 volume;
  volume.extend(glm::dvec3(-4e-8));
  volume.extend(glm::dvec3(40, 40, 10) + 4e-8);
  const geometry::Box3 box =
      engine::DisplacedSurface(counting, engine::frameOf(card.printer)).displacedBox(volume);
  EXPECT_NEAR(box.lo.z, 0.0, 1e-6);
  EXPECT_GT(counting.displaced, 0u);
  EXPECT_LT(counting.displaced, all / 3) << "of " << all;
}

TEST(Displacement, AnInsectInsideItsAmberSkipsTheExactBoxPass) {
  // Inside the block, what the insect can reach decides nothing: its
  // bounds are that reach, and the print's extent is the block's. Alone,
  // its box is the exact one of the displaced surface, inside the reach.
  auto placed = [](const world::FabWorld& w) {
    return engine::placeObjects(w, engine::frameOf(w.printer), runtime()->stageFactory());
  };
  const world::FabWorld both = amber(true, true), alone = amber(true, false), block = amber(false, true);
  const auto inBlock = placed(both), onItsOwn = placed(alone), blockOnly = placed(block);
  ASSERT_EQ(inBlock[0].name, "insect");
  const geometry::Box3 reach = inBlock[0].displaced->reach();
  EXPECT_EQ(inBlock[0].box.lo, reach.lo);
  EXPECT_EQ(inBlock[0].box.hi, reach.hi);
  const engine::VoxelBounds extent = engine::printExtent(inBlock).voxels, blockExtent = engine::printExtent(blockOnly).voxels;
  EXPECT_EQ(std::tie(extent.colLo, extent.colHi, extent.rowLo, extent.rowHi, extent.layerHi),
            std::tie(blockExtent.colLo, blockExtent.colHi, blockExtent.rowLo, blockExtent.rowHi, blockExtent.layerHi));
  const geometry::Box3 exact = onItsOwn[0].box;
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(exact.lo[a], reach.lo[a]);
    EXPECT_LT(exact.hi[a], reach.hi[a]);
  }
}

TEST(Displacement, TheInsectInAmberKeepsItsDisplacedShapeByPriority) {
  const Rendered both = test::renderThreshold(amber(true, true));
  const Rendered insect = test::renderThreshold(amber(true, false));
  const Rendered block = test::renderThreshold(amber(false, true));
  EXPECT_EQ(insect.stats.openRows, 0);
  EXPECT_EQ(both.stats.openRows, 0);
  ASSERT_GT(insect.sink->count(2), 20000);
  // The insect wins every voxel it has alone; amber fills the rest of its block.
  std::int64_t insectAgrees = 0, amberAgrees = 0, voxels = 0;
  for (const auto& [layer, slots] : block.sink->layers()) {
    for (int j = 0; j < block.sink->info().height; ++j)
      for (int i = 0; i < block.sink->info().width; ++i) {
        const int col = i + block.sink->info().originVoxel[0], row = j + block.sink->info().originVoxel[1];
        const int b = both.sink->at(col, row, layer);
        const bool inInsect = insect.sink->at(col, row, layer) != 0;
        const bool inBlock = block.sink->at(col, row, layer) != 0;
        ++voxels;
        insectAgrees += (b == 2) == inInsect;
        amberAgrees += (b == 1) == (inBlock && !inInsect);
      }
  }
  EXPECT_EQ(insectAgrees, voxels);
  EXPECT_EQ(amberAgrees, voxels);
  EXPECT_EQ(both.sink->count(2), insect.sink->count(2));
}

TEST(Displacement, SlabsGiveTheirLayersToTheInsectsBandAndPrintTheSame) {
  // Under a tight budget the insect's band of micro geometry takes much of
  // the slabs' room: through its wings they are a few layers, where below
  // it they are tens, and the print is the same as with room to spare.
  const world::FabWorld w = amber(true, true);
  const auto placed = engine::placeObjects(w, engine::frameOf(w.printer), runtime()->stageFactory());
  ASSERT_EQ(placed[0].name, "insect");
  const int insectFrom = placed[0].bounds.layerLo, insectTo = placed[0].bounds.layerHi;
  const Rendered roomy = test::renderThreshold(w);
  const Rendered tight = test::renderThreshold(w, std::size_t(8) << 20);
  EXPECT_EQ(tight.sink->layers(), roomy.sink->layers());
  int below = 0, through = std::numeric_limits<int>::max();
  for (const auto& [first, count] : tight.sink->slabs()) {
    if (first + count <= insectFrom) below = std::max(below, count);
    if (first < insectTo && first + count > insectFrom) through = std::min(through, count);
  }
  EXPECT_GT(below, 4 * through) << "slabs below the insect hold " << below << " layers, through it " << through;
}

}  // namespace
}  // namespace openfab::fablet
