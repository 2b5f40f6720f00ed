#include "core/gpu/texture_pyramid.h"

#include <algorithm>
#include <string>

#include "core/common/error.h"

namespace openfab::gpu {
namespace {

// Source texels [2j, 2j + 1] of destination texel j along an axis of
// `size` texels, clamped (Box repeats the edge) or, for Min / Max,
// widened to take in the last texel of an odd size.
struct Span {
  std::uint32_t first, last;
};
Span sourceSpan(std::uint32_t j, std::uint32_t size, std::uint32_t destSize, PyramidFilter filter) {
  std::uint32_t last = std::min(2 * j + 1, size - 1);
  if (filter != PyramidFilter::Box && j + 1 == destSize) last = size - 1;
  return {std::min(2 * j, size - 1), last};
}

// Reduces the source block under destination texel (x, y, z) channel by
// channel. Box averages exactly 2x2x2 samples (clamped coordinates repeat
// edge texels, which keeps flat images flat) with round-to-nearest.
std::uint32_t reduceBlock(const std::uint32_t* src, const std::uint32_t size[3], const std::uint32_t dest[3],
                          const std::uint32_t at[3], PyramidFilter filter) {
  Span spans[3];
  for (int a = 0; a < 3; ++a) spans[a] = sourceSpan(at[a], size[a], dest[a], filter);
  std::uint32_t acc[4];
  for (int c = 0; c < 4; ++c) acc[c] = filter == PyramidFilter::Min ? 255 : 0;
  auto visit = [&](std::uint32_t sx, std::uint32_t sy, std::uint32_t sz) {
    const std::uint32_t texel = src[(std::size_t(sz) * size[1] + sy) * size[0] + sx];
    for (int c = 0; c < 4; ++c) {
      const std::uint32_t v = (texel >> (8 * c)) & 0xffu;
      acc[c] = filter == PyramidFilter::Box ? acc[c] + v
               : filter == PyramidFilter::Min ? std::min(acc[c], v) : std::max(acc[c], v);
    }
  };
  if (filter == PyramidFilter::Box) {
    for (std::uint32_t dz = 0; dz < 2; ++dz)
      for (std::uint32_t dy = 0; dy < 2; ++dy)
        for (std::uint32_t dx = 0; dx < 2; ++dx)
          visit(std::min(spans[0].first + dx, spans[0].last), std::min(spans[1].first + dy, spans[1].last),
                std::min(spans[2].first + dz, spans[2].last));
    for (auto& c : acc) c = (c + 4) / 8;
  } else {
    for (std::uint32_t sz = spans[2].first; sz <= spans[2].last; ++sz)
      for (std::uint32_t sy = spans[1].first; sy <= spans[1].last; ++sy)
        for (std::uint32_t sx = spans[0].first; sx <= spans[0].last; ++sx) visit(sx, sy, sz);
  }
  return acc[0] | acc[1] << 8 | acc[2] << 16 | acc[3] << 24;
}

}  // namespace

TexturePyramid buildTexturePyramid(const char* name, std::uint32_t width, std::uint32_t height,
                                   std::uint32_t depth, std::span<const std::uint32_t> level0, PyramidFilter filter) {
  std::size_t expected = std::size_t(width) * height * depth;
  if (width == 0 || height == 0 || depth == 0 || level0.size() != expected)
    throw InputError(name, "texture of " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                               std::to_string(depth) + " texels needs that many texels, got " +
                               std::to_string(level0.size()));
  TexturePyramid p{width, height, depth, 1, {level0.begin(), level0.end()}};
  std::size_t levelStart = 0;
  while (width > 1 || height > 1 || depth > 1) {
    std::uint32_t w = levelSize(width, 1), h = levelSize(height, 1), d = levelSize(depth, 1);
    std::size_t nextStart = p.texels.size();
    p.texels.resize(nextStart + std::size_t(w) * h * d);
    // The source pointer is taken after the resize, which may move the array.
    const std::uint32_t* src = p.texels.data() + levelStart;
    std::uint32_t* dst = p.texels.data() + nextStart;
    const std::uint32_t size[3] = {width, height, depth};
    const std::uint32_t dest[3] = {w, h, d};
    for (std::uint32_t z = 0; z < d; ++z)
      for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
          const std::uint32_t at[3] = {x, y, z};
          dst[(std::size_t(z) * h + y) * w + x] = reduceBlock(src, size, dest, at, filter);
        }
    levelStart = nextStart;
    width = w;
    height = h;
    depth = d;
    ++p.levels;
  }
  return p;
}

}  // namespace openfab::gpu
