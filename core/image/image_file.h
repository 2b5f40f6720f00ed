#pragma once
// Reading and writing image files: fablet textures in, the support height
// map and report plots out. OpenImageIO does the work from a plugin
// (image_plugin.h) loaded on first use, so the programs that never touch
// an image (most renders, every test of the engine) do not pay for loading
// its 260 shared libraries: that took 0.4-0.8 s at every start of the
// command line (EPYC, 2026-12-22).
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image/canvas.h"

namespace openfab::image {

// An image could not be read or written, or the plugin could not be
// loaded; the message says why (callers add which file it was for).
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ImageHeader {
  int width = 0, height = 0, channels = 0;
};

// 8 bits per channel, channels interleaved, the top row first.
struct Image8 {
  ImageHeader header;
  std::vector<std::uint8_t> pixels;
};

ImageHeader readHeader(const std::filesystem::path& path);
// Any format OpenImageIO reads, converted to 8 bits per channel.
Image8 read8(const std::filesystem::path& path);
// A one-channel 16-bit PNG of width * height values, the top row first.
void writeGray16Png(const std::filesystem::path& path, int width, int height, std::span<const std::uint16_t> values);
// The canvas drawn and written as an 8-bit RGB PNG.
void writePng(const std::filesystem::path& path, const Canvas& canvas);

}  // namespace openfab::image
