#include "core/image/image_file.h"

#include "core/image/image_plugin.h"

namespace openfab::image {
namespace {

void check(const std::string& error) {
  if (!error.empty()) throw ImageError(error);
}

}  // namespace

ImageHeader readHeader(const std::filesystem::path& path) {
  ImageHeader header;
  check(plugin().readHeader(path.string(), header));
  return header;
}

Image8 read8(const std::filesystem::path& path) {
  Image8 image;
  check(plugin().read8(path.string(), image));
  return image;
}

void writeGray16Png(const std::filesystem::path& path, int width, int height, std::span<const std::uint16_t> values) {
  if (width <= 0 || height <= 0 || values.size() != std::size_t(width) * height)
    throw ImageError("a " + std::to_string(width) + " x " + std::to_string(height) + " image needs that many values, not " +
                     std::to_string(values.size()));
  check(plugin().writeGray16Png(path.string(), width, height, values.data()));
}

void writePng(const std::filesystem::path& path, const Canvas& canvas) {
  if (canvas.width <= 0 || canvas.height <= 0)
    throw ImageError("a canvas of " + std::to_string(canvas.width) + " x " + std::to_string(canvas.height) + " pixels");
  check(plugin().writePng(path.string(), canvas));
}

}  // namespace openfab::image
