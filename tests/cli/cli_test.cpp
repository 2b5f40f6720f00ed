// End-to-end tests of `openfab render` and `openfab info`.
#include <gtest/gtest.h>

#include <cstdlib>

#include <nlohmann/json.hpp>

#include "tests/cli/run_cli.h"

namespace openfab::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSamples = OPENFAB_SAMPLES;

std::string smallWorld(const std::string& mesh) {
  return R"({"printer": {"resolution_dpi": [200, 200], "layer_thickness_mm": 0.2, "build_volume_mm": [100, 100, 60],
             "materials": [{"id": 1, "name": "white", "color": "#ffffff"}, {"id": 2, "name": "black", "color": "#000000"}]},
             "shapes": [{"name": "m", "file": ")" + kSamples + "/meshes/" + mesh + R"("}, {"name": "s", "file": ")" +
         kSamples + R"(/meshes/icosphere.obj"}],
             "objects": [{"name": "m", "shape": "m", "material": 1, "transform": {"fit_height_mm": 30, "place_at": [50, 50]}},
                         {"name": "core", "shape": "s", "material": 2, "priority": 1, "transform": {"scale": 6, "translate": [50, 50, 12]}}]})";
}

TEST(Cli, RenderWritesSlicesAndManifest) {
  const fs::path dir = freshDir("render");
  writeText(dir / "w.fab", smallWorld("bunny-closed-6k.obj"));
  auto r = runCli("render " + (dir / "w.fab").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("first slice after"), std::string::npos);
  const auto manifest = nlohmann::json::parse(readText(dir / "out" / "manifest.json"));
  const int slices = manifest["slice_count"];
  EXPECT_EQ(slices, 150);  // 30 mm at 0.2 mm
  EXPECT_TRUE(fs::exists(dir / "out" / "w_00001.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "w_00150.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / ".openfab-journal.jsonl"));
  // The black material is written as (1, 1, 1) since black means void.
  EXPECT_EQ(manifest["materials"][1]["rgb"], nlohmann::json::array({1, 1, 1}));
  EXPECT_GT(manifest["materials"][1]["voxels"].get<long>(), 0);
}

TEST(Cli, OneAndTwoThreadsGiveByteIdenticalPngs) {
  const fs::path dir = freshDir("threads");
  writeText(dir / "w.fab", smallWorld("bunny-closed-6k.obj"));
  ASSERT_EQ(runCli("render -q --threads 1 " + (dir / "w.fab").string() + " -o " + (dir / "t1").string()).exitCode, 0);
  ASSERT_EQ(runCli("render -q --threads 2 " + (dir / "w.fab").string() + " -o " + (dir / "t2").string()).exitCode, 0);
  int compared = 0;
  for (const auto& e : fs::directory_iterator(dir / "t1")) {
    if (e.path().extension() != ".png") continue;
    EXPECT_EQ(readText(e.path()), readText(dir / "t2" / e.path().filename())) << e.path();
    ++compared;
  }
  EXPECT_EQ(compared, 150);
}

TEST(Cli, SlicesRangeAndResume) {
  const fs::path dir = freshDir("resume");
  writeText(dir / "w.fab", smallWorld("bunny-closed-6k.obj"));
  const std::string world = (dir / "w.fab").string();
  ASSERT_EQ(runCli("render -q " + world + " -o " + (dir / "full").string()).exitCode, 0);
  ASSERT_EQ(runCli("render -q --slices 10:20 " + world + " -o " + (dir / "part").string()).exitCode, 0);
  const auto part = nlohmann::json::parse(readText(dir / "part" / "manifest.json"));
  EXPECT_EQ(part["slice_count"], 11);
  EXPECT_FALSE(fs::exists(dir / "part" / "w_00009.png"));
  EXPECT_EQ(readText(dir / "part" / "w_00015.png"), readText(dir / "full" / "w_00015.png"));

}

TEST(Cli, InterruptedRenderLeavesNoManifestAndResumes) {
  const fs::path dir = freshDir("interrupt");
  std::string world = smallWorld("bunny-closed-6k.obj");
  // Fine enough to take several seconds, so the interrupt lands mid-render.
  world.replace(world.find("[200, 200]"), 10, "[400, 400]");
  world.replace(world.find("0.2,"), 4, "0.05,");
  writeText(dir / "w.fab", world);
  const std::string fab = (dir / "w.fab").string();
  const fs::path out = dir / "out";
  auto r = runCli("render -q " + fab + " -o " + out.string() +
                  " 2>&1 & pid=$!; j=" + (out / ".openfab-journal.jsonl").string() +
                  "; for i in $(seq 300); do [ \"$(cat $j 2>/dev/null | wc -l)\" -ge 3 ] && break; sleep 0.05; done;"
                  " kill -INT $pid; wait $pid");
  if (fs::exists(out / "manifest.json")) GTEST_SKIP() << "render finished before the interrupt";
  EXPECT_EQ(r.exitCode, 130) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / ".openfab-journal.jsonl"));
  for (const auto& e : fs::directory_iterator(out))  // no temporaries left that look like slices
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();

  auto resumed = runCli("render " + fab + " -o " + out.string() + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed after slice"), std::string::npos) << resumed.output;
  ASSERT_EQ(runCli("render -q " + fab + " -o " + (dir / "full").string()).exitCode, 0);
  int compared = 0;
  for (const auto& e : fs::directory_iterator(dir / "full")) {
    if (e.path().extension() != ".png") continue;
    ASSERT_EQ(readText(e.path()), readText(out / e.path().filename())) << e.path();
    ++compared;
  }
  EXPECT_EQ(compared, 600);
}

// A Marble fablet world whose fablet file lives next to it, so the test can
// edit it.
std::string marbleWorld(const fs::path& dir, int dpi, double layerMm) {
  fs::copy_file(kSamples + "/fablets/Marble.ofl", dir / "Marble.ofl", fs::copy_options::overwrite_existing);
  return R"({"printer": {"resolution_dpi": [)" + std::to_string(dpi) + ", " + std::to_string(dpi) +
         R"(], "layer_thickness_mm": )" + std::to_string(layerMm) + R"(, "build_volume_mm": [100, 100, 60],
             "materials": [{"id": 1, "name": "ivory", "color": "#efe9dc"}, {"id": 2, "name": "slate", "color": "#3a4150"}]},
           "shapes": [{"name": "m", "file": ")" + kSamples + R"(/meshes/bunny-closed-6k.obj"}],
           "objects": [{"name": "m", "shape": "m", "transform": {"fit_height_mm": 30, "place_at": [50, 50]},
                        "fablet": {"file": "Marble.ofl",
                                   "uniforms": {"light": "ivory", "dark": "slate", "scale": 0.5, "distortion": 4}}}],
           "render": {"dither": "floyd-steinberg"}})";
}

TEST(Cli, FabletWorldRendersBothMaterials) {
  const fs::path dir = freshDir("fablet");
  writeText(dir / "w.fab", marbleWorld(dir, 150, 0.2));
  auto r = runCli("render -q " + (dir / "w.fab").string() + " -o " + (dir / "out").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto m = nlohmann::json::parse(readText(dir / "out" / "manifest.json"));
  const double light = m["materials"][0]["voxels"].get<double>(), dark = m["materials"][1]["voxels"].get<double>();
  EXPECT_GT(light, 0.2 * (light + dark));
  EXPECT_GT(dark, 0.2 * (light + dark));
}

TEST(Cli, EditingTheFabletRestartsAResumedRender) {
  const fs::path dir = freshDir("fablet_resume");
  writeText(dir / "w.fab", marbleWorld(dir, 300, 0.1));
  const std::string fab = (dir / "w.fab").string();
  const fs::path out = dir / "out";
  runCli("render -q " + fab + " -o " + out.string() + " 2>&1 & pid=$!; j=" + (out / ".openfab-journal.jsonl").string() +
         "; for i in $(seq 600); do [ \"$(cat $j 2>/dev/null | wc -l)\" -ge 3 ] && break; sleep 0.05; done;"
         " kill -INT $pid; wait $pid");
  if (fs::exists(out / "manifest.json")) GTEST_SKIP() << "render finished before the interrupt";
  ASSERT_TRUE(fs::exists(out / ".openfab-journal.jsonl"));
  fs::copy(out, dir / "unchanged");
  // With nothing changed the render resumes...
  auto same = runCli("render " + fab + " -o " + (dir / "unchanged").string() + " --resume");
  ASSERT_EQ(same.exitCode, 0) << same.output;
  EXPECT_NE(same.output.find("resumed after slice"), std::string::npos) << same.output;
  // ...but with the same world file and an edited fablet its slices are stale.
  std::string fablet = readText(dir / "Marble.ofl");
  fablet.replace(fablet.find("0.5 + 0.5 * sin"), 15, "0.4 + 0.6 * sin");
  writeText(dir / "Marble.ofl", fablet);
  auto edited = runCli("render " + fab + " -o " + out.string() + " --resume");
  ASSERT_EQ(edited.exitCode, 0) << edited.output;
  EXPECT_EQ(edited.output.find("resumed after slice"), std::string::npos) << edited.output;
}

TEST(Cli, WithoutVulkanOnlyFabletWorldsFailAndTheyNameTheFix) {
  const fs::path dir = freshDir("no_vulkan");
  writeText(dir / "fablet.fab", marbleWorld(dir, 100, 0.5));
  writeText(dir / "plain.fab", smallWorld("bunny-closed-6k.obj"));
  // The Vulkan loader finds no driver at all.
  ::setenv("VK_ICD_FILENAMES", "/nonexistent/openfab-icd.json", 1);
  ::setenv("VK_DRIVER_FILES", "/nonexistent/openfab-icd.json", 1);
  auto fablet = runCli("render -q " + (dir / "fablet.fab").string() + " -o " + (dir / "f").string());
  auto plain = runCli("render -q " + (dir / "plain.fab").string() + " -o " + (dir / "p").string());
  ::unsetenv("VK_ICD_FILENAMES");
  ::unsetenv("VK_DRIVER_FILES");
  EXPECT_EQ(fablet.exitCode, 2) << fablet.output;
  EXPECT_NE(fablet.output.find("install mesa-vulkan-drivers"), std::string::npos) << fablet.output;
  EXPECT_FALSE(fs::exists(dir / "f" / "manifest.json"));
  EXPECT_EQ(plain.exitCode, 0) << plain.output;  // constant materials never touch Vulkan
}

TEST(Cli, GradedSampleDithersBothMaterialsAcrossSlabs) {
  const fs::path dir = freshDir("graded");
  // A small budget forces several slabs of different heights.
  auto r = runCli("render -q --memory-budget 8 " + kSamples + "/graded-bar.fab -o " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto m = nlohmann::json::parse(readText(dir / "manifest.json"));
  const double soft = m["materials"][0]["voxels"].get<double>(), hard = m["materials"][1]["voxels"].get<double>();
  EXPECT_GT(soft, 0.1 * (soft + hard));
  EXPECT_GT(hard, 0.1 * (soft + hard));
  // The per-print quality report: targets and achieved fractions agree.
  ASSERT_TRUE(m.contains("dither_quality")) << m.dump(2);
  ASSERT_EQ(m["dither_quality"]["materials"].size(), 2u);
  for (const auto& q : m["dither_quality"]["materials"])
    EXPECT_NEAR(q["achieved"].get<double>(), q["target"].get<double>(), 0.005 * q["target"].get<double>());
}

TEST(Cli, InfoPrintsObjectsBoundsAndCounts) {
  auto r = runCli("info " + kSamples + "/default.fab");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("object   core"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("slices   "), std::string::npos);
  EXPECT_NE(r.output.find("voxels   "), std::string::npos);
}

TEST(Cli, InfoNamesTheDitherAndChecksTheTileLibrary) {
  auto r = runCli("info " + kSamples + "/graded-bar-tiles.fab");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("render   dither tiles, support off"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 patterns of 3 x 3 elements, tensile diffusion"), std::string::npos) << r.output;
  // A broken library is reported by info, before any render.
  const fs::path dir = freshDir("tiles-info");
  fs::create_directories(dir / "tiles");
  fs::create_directories(dir / "meshes");
  fs::copy_file(kSamples + "/meshes/cube.obj", dir / "meshes/cube.obj");
  fs::copy_file(kSamples + "/graded-bar-tiles.fab", dir / "w.fab");
  writeText(dir / "tiles/paper-3x3.json", "{\"format\": \"openfab-tile-library\", \"version\": 7}");
  r = runCli("info " + (dir / "w.fab").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("paper-3x3.json"), std::string::npos) << r.output;
}

TEST(Cli, OpenMeshIsReportedWithItsBoundaryEdges) {
  const fs::path dir = freshDir("open");
  writeText(dir / "w.fab", smallWorld("stanford-bunny.obj"));
  auto r = runCli("info " + (dir / "w.fab").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("boundary edges"), std::string::npos) << r.output;
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"render", "info"}) {
    auto r = runCli(std::string(sub) + " --help");
    EXPECT_EQ(r.exitCode, 0) << sub;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace openfab::testing
