// The image module: files through the OpenImageIO plugin, the plugin's
// loading and its failures, and that programs which touch no image never
// load OpenImageIO (what the plugin is for).
#include "core/image/image_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/image/image_plugin.h"

namespace openfab::image {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "openfab_image_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Whether this process has OpenImageIO mapped.
bool openImageIoLoaded() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find("libOpenImageIO") != std::string::npos) return true;
  return false;
}

// CTest runs each case in its own process, and a whole run of the binary
// runs this one first: nothing has read or written an image yet.
TEST(ImagePlugin, OpenImageIoIsNotLoadedUntilAnImageIsUsed) {
  EXPECT_FALSE(openImageIoLoaded());
  readHeader(std::filesystem::path(OPENFAB_SAMPLES) / "meshes" / "spot_texture.png");
  EXPECT_TRUE(openImageIoLoaded());
}

TEST(ImagePlugin, ReadsASampleTexture) {
  const auto path = std::filesystem::path(OPENFAB_SAMPLES) / "meshes" / "spot_texture.png";
  const ImageHeader header = readHeader(path);
  const Image8 image = read8(path);
  EXPECT_GT(header.width, 0);
  EXPECT_GT(header.height, 0);
  EXPECT_EQ(image.header.width, header.width);
  EXPECT_EQ(image.header.channels, header.channels);
  EXPECT_EQ(image.pixels.size(), std::size_t(header.width) * header.height * header.channels);
}

TEST(ImagePlugin, Gray16RoundTripsThroughPng) {
  const auto path = scratch("gray16.png");
  const std::uint16_t values[] = {0, 257 * 10, 65535, 257 * 128, 257 * 200, 257};  // 3 x 2
  writeGray16Png(path, 3, 2, values);
  const Image8 back = read8(path);
  ASSERT_EQ(back.header.width, 3);
  ASSERT_EQ(back.header.height, 2);
  ASSERT_EQ(back.header.channels, 1);
  const std::uint8_t expected[] = {0, 10, 255, 128, 200, 1};  // 8 bits: value / 257
  for (int i = 0; i < 6; ++i) EXPECT_EQ(back.pixels[i], expected[i]) << i;
}

TEST(ImagePlugin, CanvasDrawsWhatItRecords) {
  Canvas canvas{40, 20, {1, 1, 1}, {}};
  canvas.box(2, 2, 10, 10, {1, 0, 0}, true);
  canvas.line(20, 15, 35, 15, {0, 0, 1});
  const auto path = scratch("canvas.png");
  writePng(path, canvas);
  const Image8 back = read8(path);
  ASSERT_EQ(back.header.channels, 3);
  auto pixel = [&](int x, int y) { return back.pixels.data() + (std::size_t(y) * back.header.width + x) * 3; };
  EXPECT_EQ(pixel(5, 5)[0], 255);  // inside the red box
  EXPECT_EQ(pixel(5, 5)[1], 0);
  EXPECT_EQ(pixel(30, 15)[2], 255);  // on the blue line
  EXPECT_EQ(pixel(30, 15)[0], 0);
  EXPECT_EQ(pixel(30, 5)[0], 255);  // background
  EXPECT_EQ(pixel(30, 5)[2], 255);
}

TEST(ImagePlugin, UnreadableFilesGiveTheReadersReason) {
  const auto path = scratch("not-an-image.png");
  std::ofstream(path) << "plain text";
  EXPECT_THROW(read8(path), ImageError);
  EXPECT_THROW(readHeader(scratch("missing.png")), ImageError);
  const std::uint16_t two[] = {1, 2};
  EXPECT_THROW(writeGray16Png(scratch("short.png"), 3, 2, two), ImageError);
  EXPECT_THROW(writeGray16Png(scratch("no-such-dir") / "x.png", 2, 1, two), ImageError);
}

TEST(ImagePlugin, LoadingFailuresNameEveryPlaceTried) {
  const auto text = scratch("plugin.txt");
  std::ofstream(text) << "not a library";
  const auto missing = scratch("missing-plugin.so");
  try {
    // libz is a shared library but not a plugin.
    loadPlugin({missing, text, "/lib/x86_64-linux-gnu/libz.so.1"});
    FAIL() << "no candidate is a plugin";
  } catch (const ImageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(missing.string() + ": not found"), std::string::npos) << message;
    EXPECT_NE(message.find(text.string() + ": "), std::string::npos) << message;
    EXPECT_NE(message.find("libz.so.1: not an OpenFab image plugin"), std::string::npos) << message;
  }
}

TEST(ImagePlugin, TheFirstCandidateThatLoadsIsUsed) {
  const std::vector<std::filesystem::path> candidates = pluginCandidates();
  ASSERT_FALSE(candidates.empty());
  std::vector<std::filesystem::path> paths{scratch("missing-plugin.so")};
  paths.insert(paths.end(), candidates.begin(), candidates.end());
  EXPECT_EQ(loadPlugin(paths).abi, kPluginAbi);
}

}  // namespace
}  // namespace openfab::image
