#include "core/export/printer_profile.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/common/error.h"
#include "export_test_support.h"

namespace openfab::exporter {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parsePrinterProfile(text, "my.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"({"name": "mine", "resolution": {"dpiX": 300, "dpiY": 300, "layerThicknessMm": 0.03},
  "buildVolumeMm": [100, 100, 100], "formats": ["voxel-png"]})";

TEST(PrinterProfile, ShippedProfilesLoadByName) {
  for (const char* name : {"polyjet-600x300", "polyjet-600x600", "connex500", "mipsl-two-material", "msla-2560x1620"}) {
    SCOPED_TRACE(name);
    const PrinterProfile p = loadPrinterProfile(name);
    EXPECT_EQ(p.printer.name, name);
    EXPECT_FALSE(p.settings.formats.empty());
  }
}

TEST(PrinterProfile, PolyJetProfilesFollowTheVoxelPrintConventions) {
  const auto p = loadPrinterProfile("polyjet-600x300");
  EXPECT_EQ(p.printer.dpiX, 600);
  EXPECT_EQ(p.printer.dpiY, 300);
  EXPECT_DOUBLE_EQ(p.printer.layerThicknessMm, 0.027);
  EXPECT_EQ(p.settings.sliceDigits, 4);
  EXPECT_TRUE(p.settings.wants(ExportFormat::VoxelPngStack));
  EXPECT_TRUE(p.settings.wants(ExportFormat::MaterialMasks));
  EXPECT_EQ(loadPrinterProfile("polyjet-600x600").printer.dpiY, 600);
}

TEST(PrinterProfile, Connex500HasTwoModelMaterialsPlusSupportAndTakesMeshes) {
  const auto p = loadPrinterProfile("connex500");
  ASSERT_TRUE(p.printer.supportMaterialId.has_value());
  ASSERT_EQ(p.printer.materials.size(), 1u);
  EXPECT_EQ(p.printer.materials[0].id, *p.printer.supportMaterialId);
  EXPECT_EQ(p.settings.maxModelMaterials, 2);
  EXPECT_EQ(p.settings.maxTriangles, 10000000);
  EXPECT_TRUE(p.settings.wants(ExportFormat::SurfaceMeshes));
}

TEST(PrinterProfile, MaskProjectionPrintersFitTheirDisplays) {
  const auto mipsl = loadPrinterProfile("mipsl-two-material");
  ASSERT_TRUE(mipsl.settings.maskProjection);
  EXPECT_EQ(mipsl.settings.maskProjection->blockPixels, 15);
  EXPECT_EQ(mipsl.settings.maxModelMaterials, 2);
  const auto msla = loadPrinterProfile("msla-2560x1620");
  ASSERT_TRUE(msla.settings.maskProjection);
  EXPECT_EQ(msla.settings.maskProjection->displayWidth, 2560);
  EXPECT_EQ(msla.settings.maskProjection->displayHeight, 1620);
  EXPECT_DOUBLE_EQ(msla.printer.layerThicknessMm, 0.05);
  // The build plate at the printer's resolution is exactly the display.
  for (const auto* p : {&mipsl, &msla}) {
    const auto& m = *p->settings.maskProjection;
    EXPECT_NEAR(p->printer.buildVolumeMm[0] / p->printer.voxelSizeMm(0) * m.blockPixels, m.displayWidth, 1e-6);
    EXPECT_NEAR(p->printer.buildVolumeMm[1] / p->printer.voxelSizeMm(1) * m.blockPixels, m.displayHeight, 1e-6);
  }
}

TEST(PrinterProfile, UserProfilesComeFirstOnTheSearchPath) {
  const auto dir = testing::scratchFolder("user-profiles");
  std::filesystem::create_directories(dir / "openfab" / "printers");
  std::string text = kMinimal;
  std::ofstream(dir / "openfab" / "printers" / "connex500.json") << text;
  ::setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  const auto p = loadPrinterProfile("connex500");
  ::unsetenv("XDG_CONFIG_HOME");
  EXPECT_EQ(p.printer.name, "mine");
  EXPECT_EQ(p.source, dir / "openfab" / "printers" / "connex500.json");
}

TEST(PrinterProfile, UnknownNameListsTheKnownOnes) {
  try {
    loadPrinterProfile("nosuchprinter");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchprinter"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("connex500"), std::string::npos) << e.what();
  }
}

TEST(PrinterProfile, BadJsonNamesLineAndColumn) {
  EXPECT_NE(errorOf("{\n  \"name\": \"x\",\n  oops\n}").find("my.json:3:"), std::string::npos)
      << errorOf("{\n  \"name\": \"x\",\n  oops\n}");
}

TEST(PrinterProfile, BadFieldsNameTheField) {
  std::string noDpi = kMinimal;
  noDpi.replace(noDpi.find("\"dpiX\": 300"), 11, "\"dpiX\": -3");
  EXPECT_NE(errorOf(noDpi).find("my.json.resolution.dpiX"), std::string::npos) << errorOf(noDpi);
  std::string badFormat = kMinimal;
  badFormat.replace(badFormat.find("voxel-png"), 9, "gcode");
  EXPECT_NE(errorOf(badFormat).find("unknown format 'gcode'"), std::string::npos) << errorOf(badFormat);
  std::string noMask = kMinimal;
  noMask.replace(noMask.find("voxel-png"), 9, "mask-projection");
  EXPECT_NE(errorOf(noMask).find("maskProjection"), std::string::npos) << errorOf(noMask);
}

TEST(PrinterProfile, ResolutionBeyondImageLimitsIsRefused) {
  std::string huge = kMinimal;
  huge.replace(huge.find("[100, 100, 100]"), 15, "[9000, 9000, 100]");
  huge.replace(huge.find("\"dpiX\": 300"), 11, "\"dpiX\": 19000");
  const std::string error = errorOf(huge);
  EXPECT_NE(error.find("exceeds the PNG limit"), std::string::npos) << error;
}

TEST(PrinterProfile, WorldMaterialsGoOnTheProfileMachine) {
  const auto connex = loadPrinterProfile("connex500");
  world::Printer world;
  world.materials = {{1, "VeroWhite", {250, 250, 250}}, {2, "TangoBlack", {0, 0, 0}}};
  const auto p = printerForWorld(connex, world);
  ASSERT_EQ(p.materials.size(), 3u);
  EXPECT_EQ(p.materials[0].name, "VeroWhite");
  EXPECT_EQ(p.materials[2].id, *p.supportMaterialId);
  EXPECT_EQ(p.dpiX, 600);
  world.materials.push_back({3, "Third", {1, 2, 3}});
  EXPECT_THROW(printerForWorld(connex, world), InputError);
  world.materials = {{705, "Clash", {1, 2, 3}}};
  EXPECT_THROW(printerForWorld(connex, world), InputError);
}

}  // namespace
}  // namespace openfab::exporter
