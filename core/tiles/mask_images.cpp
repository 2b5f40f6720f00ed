#include "core/tiles/mask_images.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/common/error.h"

namespace openfab::tiles {

std::vector<std::uint8_t> maskPng(const MaskLayer& layer, std::uint8_t slot, int block) {
  if (block < 1) throw InputError("mask images", "block size must be >= 1 pixel");
  const long long w = (long long)layer.nx * block, h = (long long)layer.ny * block;
  if (w > output::kMaxPngDimension || h > output::kMaxPngDimension)
    throw InputError("mask images", "mask of " + std::to_string(w) + " x " + std::to_string(h) +
                                        " pixels exceeds the PNG limit; use a smaller block");
  output::PngFormat format;
  format.width = int(w), format.height = int(h), format.channels = 1, format.bitDepth = 1;
  return output::encodePng(format, [&](int row, std::uint8_t* out) {
    const std::uint8_t* voxels = layer.slots.data() + std::size_t(row / block) * layer.nx;
    std::memset(out, 0, std::size_t((w + 7) / 8));
    for (long long px = 0; px < w; ++px)
      if (voxels[px / block] == slot) out[px >> 3] |= std::uint8_t(0x80 >> (px & 7));
  });
}

std::vector<std::uint8_t> layerMaterials(const MaskLayer& layer) {
  std::array<bool, 256> seen{};
  for (std::uint8_t s : layer.slots) seen[s] = true;
  std::vector<std::uint8_t> out;
  for (int s = 1; s < 256; ++s)
    if (seen[s]) out.push_back(std::uint8_t(s));
  return out;
}

}  // namespace openfab::tiles
