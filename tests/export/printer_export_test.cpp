// End-to-end exports through every shipped profile, judged by independent
// readers: OpenImageIO decodes the PNGs, libzip opens the SL1 packages,
// lib3mf the 3MF and admesh the STLs.
#include "core/export/printer_export.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <map>

#include "core/common/checksum.h"
#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"
#include "export_test_support.h"
#include "synthetic_print.h"

namespace openfab::exporter {
namespace {

using nlohmann::json;

struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};

Decoded decode(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  Decoded d;
  if (!in) return d;
  const auto& spec = in->spec();
  d.width = spec.width;
  d.height = spec.height;
  d.channels = spec.nchannels;
  d.pixels.resize(std::size_t(d.width) * d.height * d.channels);
  EXPECT_TRUE(in->read_image(0, 0, 0, d.channels, OIIO::TypeDesc::UINT8, d.pixels.data())) << path;
  return d;
}

json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// The synthetic two-material print on a profile's machine.
testing::SyntheticPrint printFor(const PrinterProfile& profile) {
  world::Printer worldPrinter;
  worldPrinter.materials = {{1, "Red", {200, 30, 30}}, {2, "Black", {0, 0, 0}}};
  if (profile.settings.maxModelMaterials == 1) worldPrinter.materials.resize(1);
  const world::Printer printer = printerForWorld(profile, worldPrinter);
  const auto shape = testing::makeTwoMaterialPrint(24);
  const std::uint8_t support = printer.supportMaterialId ? std::uint8_t(printer.materials.size()) : 0;
  const int models = int(worldPrinter.materials.size());
  return testing::makePrint(shape.info.width, shape.info.height, shape.info.layerCount,
                            [&](int x, int y, int z) -> std::uint8_t {
                              const std::uint8_t s = shape.layer(z)[std::size_t(y) * shape.info.width + x];
                              if (s == 3) return support;
                              return s > models ? std::uint8_t(models) : s;
                            }, printer);
}

std::filesystem::path exportWith(const std::string& profileName, const std::string& folder, int slabLayers = 5) {
  const auto profile = loadPrinterProfile(profileName);
  const auto dir = testing::scratchFolder(folder);
  PrinterExport exporter(profile, {dir, false, "test", std::nullopt});
  testing::feed(exporter, printFor(profile), slabLayers);
  return dir;
}

std::int64_t manifestVoxels(const json& manifest, const std::string& name) {
  for (const auto& m : manifest["voxels"]["materials"])
    if (m["name"] == name) return m["voxels"].get<std::int64_t>();
  return -1;
}

const json* output(const json& manifest, const std::string& format) {
  for (const auto& o : manifest["outputs"])
    if (o["format"] == format) return &o;
  return nullptr;
}

// The checked outputs of one format: present, and every file it lists has
// the size and CRC-32 the manifest says.
const json& checkedOutput(const std::filesystem::path& dir, const json& manifest, const std::string& format);

void expectChecksumsMatch(const std::filesystem::path& dir, const json& out) {
  for (const auto& f : out["files"]) {
    const auto bytes = testing::readBytes(dir / out["folder"].get<std::string>() / f["name"].get<std::string>());
    EXPECT_EQ(bytes.size(), f["bytes"].get<std::size_t>()) << f["name"];
    EXPECT_EQ(crc32Hex(crc32Of(bytes)), f["crc32"].get<std::string>()) << f["name"];
  }
}

const json& checkedOutput(const std::filesystem::path& dir, const json& manifest, const std::string& format) {
  const json* out = output(manifest, format);
  if (!out) throw std::runtime_error("the manifest has no " + format + " output");
  expectChecksumsMatch(dir, *out);
  return *out;
}

TEST(PrinterExport, PolyJetStackDecodesAndCountsMatchTheManifest) {
  const auto dir = exportWith("polyjet-600x300", "polyjet");
  const json manifest = readJson(dir / "export-manifest.json");
  const auto print = printFor(loadPrinterProfile("polyjet-600x300"));
  const auto truth = print.slotCounts();
  EXPECT_EQ(manifestVoxels(manifest, "Red"), truth[1]);
  EXPECT_EQ(manifestVoxels(manifest, "Black"), truth[2]);

  // RGB slices: every colour's pixel count over the stack equals the
  // manifest's voxels; black material became (1,1,1), void is (0,0,0).
  std::map<std::array<int, 3>, std::int64_t> colours;
  for (int layer = 0; layer < print.info.layerCount; ++layer) {
    char name[32];
    std::snprintf(name, sizeof name, "part_%04d.png", layer + 1);
    const Decoded d = decode(dir / "voxel-png" / name);
    ASSERT_EQ(d.channels, 3);
    ASSERT_EQ(d.width, print.info.width);
    for (std::size_t p = 0; p < d.pixels.size(); p += 3)
      ++colours[{d.pixels[p], d.pixels[p + 1], d.pixels[p + 2]}];
  }
  EXPECT_EQ((colours[{200, 30, 30}]), manifestVoxels(manifest, "Red"));
  EXPECT_EQ((colours[{1, 1, 1}]), manifestVoxels(manifest, "Black"));
  EXPECT_EQ((colours[{0, 0, 0}]), manifest["voxels"]["voidVoxels"].get<std::int64_t>());

  // One-bit masks: per material, set pixels equal its voxels.
  const json& masks = checkedOutput(dir, manifest, "material-masks");
  for (const auto& channel : masks["channels"]) {
    std::int64_t on = 0;
    for (const auto& f : masks["files"]) {
      const std::string name = f["name"];
      if (name.rfind(channel["name"].get<std::string>() + "/", 0) != 0) continue;
      const Decoded d = decode(dir / "material-masks" / name);
      EXPECT_EQ(d.channels, 1);
      for (auto v : d.pixels) on += v != 0;
    }
    EXPECT_EQ(on, channel["voxels"].get<std::int64_t>()) << channel["name"];
  }
  EXPECT_EQ(masks["channels"][0]["voxels"].get<std::int64_t>(), truth[1]);
}

TEST(PrinterExport, Connex500WritesClosedMeshesA3mfAndTheSupportMap) {
  const auto dir = exportWith("connex500", "connex");
  const json manifest = readJson(dir / "export-manifest.json");
  checkedOutput(dir, manifest, "meshes");
  for (const char* stl : {"part_m1_Red.stl", "part_m2_Black.stl"}) {
    const auto verdict = testing::runAdmesh(dir / "meshes" / stl);
    EXPECT_TRUE(verdict.closedManifold()) << stl << "\n" << verdict.output;
  }
  const auto model = geometry::readWith3mf(dir / "meshes" / "part.3mf");
  EXPECT_EQ(model.fileMaterials.size(), 2u);

  const json* support = output(manifest, "support-map");
  ASSERT_TRUE(support);
  const auto print = printFor(loadPrinterProfile("connex500"));
  EXPECT_EQ((*support)["supportVoxels"].get<std::int64_t>(), print.slotCounts()[3]);
  auto in = OIIO::ImageInput::open((dir / "support-map" / "part_support_height.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  std::vector<std::uint16_t> heights(std::size_t(print.info.width) * print.info.height);
  ASSERT_TRUE(in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, heights.data()));
  // Each column's value is its top model layer + 1.
  for (int y = 0; y < print.info.height; ++y)
    for (int x = 0; x < print.info.width; ++x) {
      int top = 0;
      for (int z = 0; z < print.info.layerCount; ++z) {
        const auto s = print.layer(z)[std::size_t(y) * print.info.width + x];
        if (s != 0 && s != 3) top = z + 1;
      }
      ASSERT_EQ(heights[std::size_t(y) * print.info.width + x], top) << x << "," << y;
    }
}

TEST(PrinterExport, MaskProjectionPackagesHoldBlocksConfigAndThumbnail) {
  const auto dir = exportWith("mipsl-two-material", "mipsl");
  const json manifest = readJson(dir / "export-manifest.json");
  const json& mp = checkedOutput(dir, manifest, "mask-projection");
  const auto print = printFor(loadPrinterProfile("mipsl-two-material"));
  // 8-bit masks at the display's size; white pixels = 15x15 per voxel.
  for (const auto& channel : mp["channels"]) {
    std::int64_t white = 0;
    for (int layer = 0; layer < print.info.layerCount; ++layer) {
      char name[32];
      std::snprintf(name, sizeof name, "part%05d.png", layer);
      const Decoded d = decode(dir / "mask-projection" / channel["name"].get<std::string>() / name);
      ASSERT_EQ(d.width, 1920);
      ASSERT_EQ(d.height, 1080);
      for (auto v : d.pixels) {
        EXPECT_TRUE(v == 0 || v == 255);
        white += v == 255;
      }
    }
    EXPECT_EQ(white, channel["voxels"].get<std::int64_t>() * 15 * 15) << channel["name"];
  }
  // The SL1 zip: config.ini, every layer, the thumbnail.
  for (const auto& package : mp["packages"]) {
    int error = 0;
    zip_t* zip = zip_open((dir / "mask-projection" / package["name"].get<std::string>()).c_str(), ZIP_RDONLY, &error);
    ASSERT_TRUE(zip) << package["name"];
    EXPECT_EQ(zip_get_num_entries(zip, 0), print.info.layerCount + 2);
    EXPECT_GE(zip_name_locate(zip, "thumbnail/thumbnail400x400.png", 0), 0);
    EXPECT_GE(zip_name_locate(zip, "part00000.png", 0), 0);
    zip_stat_t st;
    ASSERT_EQ(zip_stat(zip, "config.ini", 0, &st), 0);
    std::string ini(st.size, '\0');
    zip_file_t* f = zip_fopen(zip, "config.ini", 0);
    zip_fread(f, ini.data(), st.size);
    zip_fclose(f);
    zip_close(zip);
    EXPECT_NE(ini.find("layerHeight = 0.5\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("expTime = 12\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("expTimeFirst = 40\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("display_pixels_x = 1920\n"), std::string::npos) << ini;
    EXPECT_NE(ini.find("numFast = " + std::to_string(print.info.layerCount) + "\n"), std::string::npos);
  }
}

TEST(PrinterExport, SingleVatMslaCuresEveryMaterialInOnePackage) {
  const auto dir = exportWith("msla-2560x1620", "msla");
  const json manifest = readJson(dir / "export-manifest.json");
  const json* mp = output(manifest, "mask-projection");
  ASSERT_TRUE(mp);
  ASSERT_EQ((*mp)["channels"].size(), 1u);
  const auto counts = printFor(loadPrinterProfile("msla-2560x1620")).slotCounts();
  EXPECT_EQ((*mp)["channels"][0]["voxels"].get<std::int64_t>(), counts[1]);
  EXPECT_TRUE(std::filesystem::exists(dir / "mask-projection" / "part_resin.sl1"));
  const Decoded d = decode(dir / "mask-projection" / "resin" / "part00010.png");
  EXPECT_EQ(d.width, 2560);
  EXPECT_EQ(d.height, 1620);
}

TEST(PrinterExport, ResumedExportEqualsAnUninterruptedOne) {
  for (const char* profileName : {"polyjet-600x300", "connex500", "mipsl-two-material"}) {
    SCOPED_TRACE(profileName);
    const auto profile = loadPrinterProfile(profileName);
    const auto print = printFor(profile);
    const auto reference = exportWith(profileName, std::string("ref-") + profileName, 4);
    const auto dir = testing::scratchFolder(std::string("resume-") + profileName);
    {
      PrinterExport crashed(profile, {dir, false, "test", std::nullopt});
      testing::feed(crashed, print, 4, true, 2);
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "export-manifest.json"));
    PrinterExport resumed(profile, {dir, true, "test", std::nullopt});
    resumed.begin(print.info);
    EXPECT_EQ(resumed.resumeFromLayer(), 8);
    testing::feed(resumed, print, 4, false);
    ASSERT_EQ(testing::listFiles(dir), testing::listFiles(reference));
    for (const auto& f : testing::listFiles(dir)) {
      // 3MF zips carry their write time; manifests carry timings.
      if (f.ends_with(".3mf") || f.ends_with(".json")) continue;
      EXPECT_EQ(testing::readBytes(dir / f), testing::readBytes(reference / f)) << f;
    }
    const json a = readJson(dir / "export-manifest.json"), b = readJson(reference / "export-manifest.json");
    EXPECT_EQ(a["voxels"], b["voxels"]);
  }
}

TEST(PrinterExport, FullDiskIsAnInputErrorAndLeavesNoManifest) {
  const auto profile = loadPrinterProfile("mipsl-two-material");
  const auto dir = testing::scratchFolder("export-full");
  PrinterExport exporter(profile, {dir, false, "test", std::nullopt});
  {
    testing::FileSizeLimit limit(3000);  // a 1920x1080 mask is larger
    EXPECT_THROW(testing::feed(exporter, printFor(profile), 5), InputError);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "export-manifest.json"));
  // Whatever PNG did get its final name decodes completely.
  for (const auto& f : testing::listFiles(dir)) {
    if (!f.ends_with(".png")) continue;
    EXPECT_EQ(decode(dir / f).width, 1920) << f;
  }
}

TEST(PrinterExport, PrintLargerThanTheDisplayIsRefused) {
  const auto profile = loadPrinterProfile("mipsl-two-material");
  auto print = printFor(profile);
  print.info.width = 200;  // 200 * 15 px > 1920
  PrinterExport exporter(profile, {testing::scratchFolder("too-wide"), false, "test", std::nullopt});
  try {
    exporter.begin(print.info);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("display"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace openfab::exporter
