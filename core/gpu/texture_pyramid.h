#pragma once
// Mip pyramids of RGBA8 textures in the layout shaders/openfl/texture.glsl
// reads: level 0, then each smaller level, row-major, one packed uint per
// texel (R in the low byte), all in one array that is uploaded as is.
#include <cstdint>
#include <span>
#include <vector>

namespace openfab::gpu {

struct TexturePyramid {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t depth = 1;   // 1 for 2D textures
  std::uint32_t levels = 0;  // down to 1x1(x1)
  std::vector<std::uint32_t> texels;
};

// Size of `level` along an axis whose level-0 size is `size`.
constexpr std::uint32_t levelSize(std::uint32_t size, std::uint32_t level) {
  std::uint32_t s = level < 32 ? size >> level : 0;
  return s > 0 ? s : 1;
}

// How a level is reduced from the one above it, channel by channel.
enum class PyramidFilter {
  Box,  // 2x2(x2) average with rounding: the mip levels samplers read
  Min,  // minimum: lower bounds for interval evaluation
  Max,  // maximum: upper bounds
};

// Builds every level down to 1x1(x1). Box: odd sizes repeat their last
// row / column / slice. Min / Max: the last texel of an odd size joins the
// block before it, so every level-0 texel is in exactly one block of each
// level (texel x of level 0 lies in block min(x >> l, size_l - 1)).
// `level0` holds width*height*depth texels; a size of zero or a wrong
// texel count throws InputError naming `name`.
TexturePyramid buildTexturePyramid(const char* name, std::uint32_t width, std::uint32_t height,
                                   std::uint32_t depth, std::span<const std::uint32_t> level0,
                                   PyramidFilter filter = PyramidFilter::Box);

}  // namespace openfab::gpu
