// exportWorld(): a real fab world through the engine onto a printer profile
// (the code path of `openfab export` and of the Studio's one-click export).
#include "core/export/export_world.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"
#include "core/material/standard_stages.h"
#include "core/world/world_file.h"
#include "export_test_support.h"

namespace openfab::exporter {
namespace {

const std::string kWorld = std::string(OPENFAB_TEST_DATA) + "/export/two-materials.fab";

engine::RenderOptions renderOptions() {
  engine::RenderOptions o;
  o.jobName = "two";
  o.memoryBudgetBytes = 64u << 20;
  return o;
}

TEST(ExportWorld, Connex500MeshesEncloseTheWorldsSolids) {
  const auto dir = testing::scratchFolder("world-connex");
  exportWorld(world::loadFabWorld(kWorld), loadPrinterProfile("connex500"), {dir, false, "", std::nullopt},
              renderOptions());
  std::ifstream in(dir / "export-manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest["profile"]["name"], "connex500");
  // The world's materials on the Connex, its support material added.
  ASSERT_EQ(manifest["voxels"]["materials"].size(), 3u);
  EXPECT_EQ(manifest["voxels"]["materials"][2]["name"], "FullCure705 support");
  for (const char* stl : {"two_m1_hard.stl", "two_m2_soft.stl"})
    EXPECT_TRUE(testing::runAdmesh(dir / "meshes" / stl).closedManifold()) << stl;
  // A 6 mm cube around a 2.5 mm ball; a separate 1.5 mm ball of soft. The
  // icosphere's volume is within 1 % of the sphere's.
  const double ball = 4.0 / 3.0 * 3.14159265 * 2.5 * 2.5 * 2.5, small = 4.0 / 3.0 * 3.14159265 * 1.5 * 1.5 * 1.5;
  const double hard = geometry::readMeshFile(dir / "meshes" / "two_m1_hard.stl").enclosedVolume();
  const double soft = geometry::readMeshFile(dir / "meshes" / "two_m2_soft.stl").enclosedVolume();
  EXPECT_NEAR(hard, 216 - ball, 0.03 * (216 - ball));
  EXPECT_NEAR(soft, ball + small, 0.03 * (ball + small));
}

TEST(ExportWorld, TheTweezersSampleExportsItsMaskImagesForTheMipSlPrototype) {
  // The sample README's command: tile-dithered tweezers on the paper's
  // two-material MIP-SL machine, one mask per material and layer.
  const auto dir = testing::scratchFolder("world-tweezers");
  engine::RenderOptions o = renderOptions();
  o.jobName = "tweezers";
  o.stages = material::makeStandardStage;
  exportWorld(world::loadFabWorld(std::string(OPENFAB_SAMPLES) + "/tweezers.fab"), loadPrinterProfile("mipsl-two-material"),
              {dir, false, "", std::nullopt}, o);
  std::ifstream in(dir / "export-manifest.json");
  const auto manifest = nlohmann::json::parse(in);
  const auto& channels = manifest["outputs"][0]["channels"];
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_GT(channels[0]["voxels"].get<int>(), 1000);  // soft grip pads and transitions
  EXPECT_GT(channels[1]["voxels"].get<int>(), 1000);  // hard hinge and arms
  EXPECT_EQ(manifest["layers"]["count"], 16);         // 8 mm of 0.5 mm layers
}

TEST(ExportWorld, WorldTooLargeForTheMachineIsRefused) {
  world::FabWorld world = world::loadFabWorld(kWorld);
  world.objects[0].transform[3][0] = 200;  // the block moves off a 64 x 36 mm plate
  try {
    exportWorld(world, loadPrinterProfile("mipsl-two-material"),
                {testing::scratchFolder("world-big"), false, "", std::nullopt}, renderOptions());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block"), std::string::npos) << e.what();
  }
}

TEST(ExportWorld, SingleVatPrinterRefusesTwoMaterials) {
  try {
    exportWorld(world::loadFabWorld(kWorld), loadPrinterProfile("msla-2560x1620"),
                {testing::scratchFolder("world-vat"), false, "", std::nullopt}, renderOptions());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds at most 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace openfab::exporter
