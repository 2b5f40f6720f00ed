// Fablets as volume stages: the Marble fablet's mixtures equal the C++
// reference of its noise, and bad bindings are reported with the object and
// the field.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/common/error.h"
#include "core/engine/render.h"
#include "core/fablet/fablet_runtime.h"
#include "core/fablet/kernel.h"
#include "core/gpu/reference/noise.h"
#include "tests/fablet/fablet_test_support.h"
#include "tests/support/test_worlds.h"

namespace openfab::fablet {
namespace {

// Small dispatches: several chunks even for small tests.
std::shared_ptr<FabletRuntime> runtime() { return test::runtime(openfl::abi::kDefaultLoopLimit, 1000); }

world::FabWorld marbleWorld(nlohmann::json uniforms) {
  world::FabWorld w = testing::emptyWorld(100, 0.2, {60, 60, 60});
  world::Object o;
  o.name = "block";
  o.shape = w.addShape("block", testing::boxMesh({10, 10, 0}, {14, 13, 3}));
  o.fablet = world::FabletBinding{std::string(OPENFAB_SAMPLES) + "/fablets/Marble.ofl", std::move(uniforms), std::nullopt};
  w.addObject(o);
  return w;
}

const nlohmann::json kMarble = {{"light", "a"}, {"dark", "c"}, {"scale", 1.7}, {"distortion", 4.0}};

std::string errorOf(const world::FabWorld& w, std::shared_ptr<FabletRuntime> rt = runtime()) {
  try {
    rt->makeStage(w, w.objects[0], {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FabletStage, MarbleMixturesMatchTheCppReference) {
  const world::FabWorld w = marbleWorld(kMarble);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  ASSERT_EQ(stage->maxMaterials(), 2);
  // Its two Material uniforms, "a" and "c": slots 1 and 3.
  EXPECT_EQ(stage->possibleSlots(), engine::slotBit(1) | engine::slotBit(3));

  engine::SlabInfo slab;
  slab.columns = 20;
  slab.rows = 15;
  slab.layers = 4;
  slab.originColumn = 37;
  slab.originRow = 38;
  slab.firstLayer = 3;
  slab.frame = engine::frameOf(w.printer);
  std::vector<engine::VoxelSpan> spans;
  for (int z = 0; z < slab.layers; ++z)
    for (int y = 0; y < slab.rows; y += 2) spans.push_back({z, y, 1 + y % 3, slab.columns - 1});
  engine::MixtureGrid mixtures(slab.voxelCount(), 2);
  stage->evaluate({slab, spans}, mixtures);

  int checked = 0;
  float worst = 0;
  for (const auto& s : spans)
    for (int x = s.x0; x < s.x1; ++x) {
      const std::size_t v = slab.index(s.layer, s.row, x);
      // The voxel centre as the kernel computes it: (index + 0.5) * size in float.
      const glm::vec3 index(slab.originColumn + x, slab.originRow + s.row, slab.firstLayer + s.layer);
      const glm::vec3 p = (index + 0.5f) * glm::vec3(slab.frame.voxelSizeMm);
      const float vein = 0.5f + 0.5f * std::sin(p.x * 1.7f + 4.0f * gpu::reference::turbulence(p * 1.7f, 3, 2.0f, 0.5f));
      float light = 0, dark = 0;
      for (int e = 0; e < mixtures.size(v); ++e) {
        if (mixtures.materials(v)[e] == 1) light = mixtures.quantities(v)[e];
        if (mixtures.materials(v)[e] == 3) dark = mixtures.quantities(v)[e];
      }
      worst = std::max({worst, std::abs(light - vein), std::abs(dark - (1 - vein))});
      ++checked;
    }
  EXPECT_GT(checked, 500);
  // The kernel against the C++ reference to 1e-5, and shares kept in
  // steps of 2^-15 (engine/mixture.h): at most half a step more.
  EXPECT_LT(worst, 1e-5f + 0.5f / 32768);
  // Voxels outside the spans are untouched (void).
  EXPECT_EQ(mixtures.size(slab.index(0, 1, 5)), 0);
}

// A fablet of 17 Material uniforms m0..m16 bound to printer materials
// 1..17, giving m_i amount i; voxels whose centre is past x = 11 mm get all
// of them, the others all but m0 and m5 (amounts 0 and -5 there).
world::FabWorld manyMaterialsWorld() {
  std::string uniforms, sets;
  for (int i = 0; i < 17; ++i) {
    uniforms += "Material m" + std::to_string(i) + "; ";
    const std::string amount = i == 0 ? "past" : i == 5 ? "5.0 * (2.0 * past - 1.0)" : std::to_string(i);
    sets += "mc.Set(m" + std::to_string(i) + ", " + amount + ");\n";
  }
  const auto path = test::writeFablet(
      "many.ofl", "fablet Many { @uniform { " + uniforms + "}\n@Volume(@varying { VolumeAttributes attr }) {\n"
                  "  float past = attr.voxelCenter.x > 11.0 ? 1.0 : 0.0;\n  MaterialComposition mc;\n" + sets +
                  "  return mc; } }\n");
  world::FabWorld w = marbleWorld({});
  nlohmann::json bound;
  for (int i = 0; i < 17; ++i) {
    const auto grey = static_cast<std::uint8_t>(10 * i);
    if (i >= 3) w.addMaterial(i + 1, "x" + std::to_string(i), {grey, grey, grey});
    bound["m" + std::to_string(i)] = i < 3 ? std::string(1, char('a' + i)) : "x" + std::to_string(i);
  }
  w.objects[0].fablet = world::FabletBinding{path, bound, std::nullopt};
  return w;
}

TEST(FabletStage, MaterialsPresentAreKeptInTheFabletsOrderUpToSixteen) {
  const world::FabWorld w = manyMaterialsWorld();
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  ASSERT_EQ(stage->maxMaterials(), 16);
  engine::SlabInfo slab;
  slab.columns = 5, slab.rows = 3, slab.layers = 2;
  slab.originColumn = 40;  // centres at x = 10.29, 10.54, ... 11.30 mm (100 DPI): the spans stay below 11
  slab.frame = engine::frameOf(w.printer);
  std::vector<engine::VoxelSpan> spans;
  for (int z = 0; z < slab.layers; ++z)
    for (int y = 0; y < slab.rows; ++y) spans.push_back({z, y, 0, 3});
  engine::MixtureGrid mixtures(slab.voxelCount(), stage->maxMaterials());
  stage->evaluate({slab, spans}, mixtures);
  for (const auto& s : spans)
    for (int x = s.x0; x < s.x1; ++x) {
      const std::size_t v = slab.index(s.layer, s.row, x);
      ASSERT_EQ(mixtures.size(v), 15);
      // Slots 2..17 but 6 (m5), in order; shares i / (sum of 1..16 but 5).
      const auto materials = mixtures.materials(v);
      const auto shares = mixtures.quantities(v);
      int e = 0;
      for (int i = 1; i < 17; ++i) {
        if (i == 5) continue;
        EXPECT_EQ(materials[e], i + 1) << e;
        EXPECT_NEAR(shares[e], i / 131.0f, 1e-4f) << e;
        ++e;
      }
    }
}

TEST(FabletStage, AVoxelGivenMoreThanSixteenMaterialsIsReportedNamingTheFablet) {
  const world::FabWorld w = manyMaterialsWorld();
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  engine::SlabInfo slab;
  slab.columns = 5, slab.rows = 3, slab.layers = 1;
  slab.originColumn = 40;  // centres at x = 10.29 ... 11.30 mm: the last two columns get all 17
  slab.frame = engine::frameOf(w.printer);
  std::vector<engine::VoxelSpan> spans;
  for (int y = 0; y < slab.rows; ++y) spans.push_back({0, y, 0, slab.columns});
  engine::MixtureGrid mixtures(slab.voxelCount(), stage->maxMaterials());
  try {
    stage->evaluate({slab, spans}, mixtures);
    FAIL() << "17 materials in one voxel must be reported";
  } catch (const InputError& e) {
    // Element 3: the first voxel past x = 11 mm, in span order.
    EXPECT_EQ(std::string(e.what()), "fablet Many, @Volume, element 3: more than 16 materials in one voxel");
  }
}

TEST(FabletStage, ACancelStopsBeforeTheNextDispatch) {
  // Several dispatches of 1000 voxels: a cancelled batch runs none of them,
  // so the Studio's moving on waits for one dispatch at most.
  const world::FabWorld w = marbleWorld(kMarble);
  auto stage = runtime()->makeStage(w, w.objects[0], {});
  engine::SlabInfo slab;
  slab.columns = 40, slab.rows = 30, slab.layers = 2;
  slab.frame = engine::frameOf(w.printer);
  std::vector<engine::VoxelSpan> spans;
  for (int z = 0; z < slab.layers; ++z)
    for (int y = 0; y < slab.rows; ++y) spans.push_back({z, y, 0, slab.columns});
  engine::MixtureGrid mixtures(slab.voxelCount(), 2);
  CancelToken cancel;
  cancel.cancel();
  EXPECT_THROW(stage->evaluate({slab, spans, &cancel}, mixtures), CancelledError);
  for (std::size_t v = 0; v < slab.voxelCount(); ++v) ASSERT_EQ(mixtures.size(v), 0);
  CancelToken idle;
  stage->evaluate({slab, spans, &idle}, mixtures);
  EXPECT_EQ(mixtures.size(0), 2);
}

TEST(FabletStage, RendersThroughTheEngineIdenticallyOnOneAndTwoThreads) {
  const world::FabWorld w = marbleWorld(kMarble);
  const auto one = test::render(w, 1, "floyd-steinberg");
  EXPECT_GT(one->count(1), 1000);
  EXPECT_GT(one->count(3), 1000);
  EXPECT_EQ(one->count(2), 0);
  EXPECT_EQ(one->layers(), test::render(w, 2, "floyd-steinberg")->layers());
}

TEST(FabletStage, BindingErrorsNameTheObjectAndTheUniform) {
  nlohmann::json missing = kMarble;
  missing.erase("scale");
  EXPECT_NE(errorOf(marbleWorld(missing)).find("object 'block'"), std::string::npos) << errorOf(marbleWorld(missing));
  EXPECT_NE(errorOf(marbleWorld(missing)).find("uniform 'scale'"), std::string::npos);

  nlohmann::json wrongMaterial = kMarble;
  wrongMaterial["dark"] = "gold";
  EXPECT_NE(errorOf(marbleWorld(wrongMaterial)).find("'gold' is not a material of the printer"), std::string::npos);

  nlohmann::json unknown = kMarble;
  unknown["sclae"] = 1;
  EXPECT_NE(errorOf(marbleWorld(unknown)).find("uniform 'sclae'"), std::string::npos);
}

TEST(FabletStage, WhatStartsAheadServesTheStagesOrSaysWhyNot) {
  const world::FabWorld w = marbleWorld(kMarble);
  auto rt = runtime();
  rt->startAhead({w.objects[0].fablet->path});
  EXPECT_NE(rt->makeStage(w, w.objects[0], {}), nullptr);
  EXPECT_EQ(rt->device(), rt->device());
  // A fablet that fails to compile on the other thread: its error comes
  // with the stage, naming the file and line as a compile on the spot does.
  world::FabWorld broken = marbleWorld({});
  broken.objects[0].fablet->path =
      test::writeFablet("broken_ahead.ofl", "fablet Broken {\n  @Volume(@varying { VolumeAttributes attr }) {\n    return nope;\n  }\n}\n");
  auto early = runtime();
  early->startAhead({broken.objects[0].fablet->path});
  try {
    early->makeStage(broken, broken.objects[0], {});
    FAIL() << "a broken fablet made a stage";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken_ahead.ofl:3:12"), std::string::npos) << e.what();
  }
  // Opening the device failed on the other thread: the error comes with
  // the first stage that needs it.
  RuntimeOptions options;
  options.device = "no such device";
  auto wrong = std::make_shared<FabletRuntime>(options);
  wrong->startAhead({});
  try {
    wrong->makeStage(w, w.objects[0], {});
    FAIL() << "opened a device that does not exist";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--device") << e.what();
  }
}

// The Studio has the driver compile an edit's kernels as soon as it
// compiles (FabletRuntime::compileAhead). That only helps if the stages made
// from the build later run those very pipelines: the device keeps them by
// content, so a stage whose pipeline differed in any way (its bindings,
// push constants or workgroup size) would make a pipeline of its own.
TEST(FabletStage, KernelsCompiledAheadAreTheOnesItsStagesRun) {
  const std::string path = std::string(OPENFAB_SAMPLES) + "/fablets/Spikes.ofl";
  std::ifstream in(path);
  const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fablet = std::make_shared<const openfl::CompiledFablet>(openfl::compileFablet(source, path));
  ASSERT_TRUE(fablet->intervalSurface && fablet->surface && fablet->volume);

  world::FabWorld w = marbleWorld({});
  w.objects[0].fablet->path = path;
  w.objects[0].fablet->uniforms = {{"light", "a"}, {"dark", "b"},    {"core", "c"},  {"height", 0.3},
                                   {"period", 2.0}, {"stripe", 1.0}, {"depth", 0.5}};
  auto rt = runtime();
  const std::shared_ptr<gpu::Device> device = rt->device();
  const std::size_t before = device->pipelineCount();
  compileKernels(device, *fablet);
  EXPECT_EQ(device->pipelineCount(), before + 3);
  ASSERT_NE(rt->makeStage(w, w.objects[0], {{path, fablet}}), nullptr);
  EXPECT_EQ(device->pipelineCount(), before + 3);

  // The same on the runtime's own thread, which the runtime waits for
  // when it goes.
  auto other = runtime();
  const std::shared_ptr<gpu::Device> otherDevice = other->device();
  const std::size_t otherBefore = otherDevice->pipelineCount();
  other->compileAhead(fablet);
  other.reset();
  EXPECT_EQ(otherDevice->pipelineCount(), otherBefore + 3);
}

TEST(FabletStage, CompileErrorsNameTheFabletFileAndLine) {
  const auto path = test::writeFablet("broken.ofl", "fablet Broken {\n  @Volume(@varying { VolumeAttributes attr }) {\n    return nope;\n  }\n}\n");
  world::FabWorld w = marbleWorld({});
  w.objects[0].fablet->path = path;
  const std::string e = errorOf(w);
  EXPECT_NE(e.find("broken.ofl:3:12"), std::string::npos) << e;
  EXPECT_NE(e.find("nope"), std::string::npos) << e;
}

TEST(FabletStage, SurfaceOnlyFabletCannotFillVoxels) {
  const auto path = test::writeFablet("surface_only.ofl", "fablet Bump {\n  @Surface(@varying { SurfaceAttributes attr }) { return attr.n * 0.1; }\n}\n");
  world::FabWorld w = marbleWorld({});
  w.objects[0].fablet->path = path;
  EXPECT_NE(errorOf(w).find("has no @Volume phase"), std::string::npos) << errorOf(w);
}

TEST(FabletStage, RunawayLoopInARenderIsReportedNamingTheFablet) {
  const auto path = test::writeFablet("spin.ofl", "fablet Spin { @uniform { Material m; }\n"
                         "@Volume(@varying { VolumeAttributes attr }) {\n"
                         "  float x = attr.voxelCenter.x;\n"
                         "  while (x > -1.0) { x += 1.0; }\n"
                         "  MaterialComposition mc; mc.Set(m, 1); return mc; } }\n");
  world::FabWorld w = marbleWorld({{"m", "a"}});
  w.objects[0].fablet->path = path;
  engine::RenderOptions options;
  // The default budget: it must be reached on lavapipe too, whose loops
  // end silently after 65535 iterations.
  options.stages = runtime()->stageFactory();
  testing::MemorySink sink;
  try {
    engine::render(w, options, sink);
    FAIL() << "a runaway loop must be reported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fablet Spin, @Volume"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than " + std::to_string(openfl::abi::kDefaultLoopLimit) + " iterations"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace openfab::fablet
