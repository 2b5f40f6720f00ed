#include "core/gpu/reference/texture.h"

#include <algorithm>
#include <cmath>

#include "core/gpu/texture_pyramid.h"

namespace openfab::gpu::reference {
namespace {

// Beyond this many texture repeats, texel indices could overflow an int.
constexpr float kMaxBoundsUv = 65536.0f;

int wrapIndex(int i, int n, Wrap mode) {
  if (mode == Wrap::Repeat) i -= n * int(std::floor(float(i) / float(n)));
  return std::clamp(i, 0, n - 1);
}

glm::vec4 unpackUnorm4x8(std::uint32_t v) {
  return glm::vec4(float(v & 0xffu), float((v >> 8) & 0xffu), float((v >> 16) & 0xffu), float(v >> 24)) / 255.0f;
}

glm::uvec3 sizeOfLevel(const Texture& t, std::uint32_t level) {
  return {levelSize(t.width, level), levelSize(t.height, level), levelSize(t.depth, level)};
}

// Up to two intervals of level-L blocks holding the level-l texels [a, b]
// (unwrapped) along an axis of level-0 size `size0`. Level-l texel i lies
// in level-L block min(i >> (L - l), size_L - 1), and a Box texel lies
// within its Min/Max block's bounds (texture_pyramid.h).
int blockSpans(int a, int b, std::uint32_t size0, std::uint32_t l, std::uint32_t L, Wrap wrap, glm::ivec2 spans[2]) {
  const int sl = int(levelSize(size0, l));
  const int sL = int(levelSize(size0, L));
  const int shift = int(L - l);
  auto block = [&](int i) { return std::min(i >> shift, sL - 1); };
  if (wrap == Wrap::Clamp) {
    spans[0] = {block(std::clamp(a, 0, sl - 1)), block(std::clamp(b, 0, sl - 1))};
    return 1;
  }
  if (b - a + 1 >= sl) {
    spans[0] = {0, sL - 1};
    return 1;
  }
  const int wa = wrapIndex(a, sl, wrap), wb = wrapIndex(b, sl, wrap);
  if (wa <= wb) {
    spans[0] = {block(wa), block(wb)};
    return 1;
  }
  spans[0] = {block(wa), sL - 1};
  spans[1] = {0, block(wb)};
  return 2;
}

}  // namespace

glm::vec4 texel(const Texture& t, glm::ivec3 c, std::uint32_t level) {
  std::uint32_t l = std::min(level, t.levels - 1u);
  std::size_t offset = t.base;
  for (std::uint32_t i = 0; i < l; ++i) {
    glm::uvec3 s = sizeOfLevel(t, i);
    offset += std::size_t(s.x) * s.y * s.z;
  }
  glm::ivec3 size(sizeOfLevel(t, l));
  int x = wrapIndex(c.x, size.x, t.wrap), y = wrapIndex(c.y, size.y, t.wrap), z = wrapIndex(c.z, size.z, t.wrap);
  return unpackUnorm4x8(t.texels[offset + (std::size_t(z) * size.y + y) * size.x + x]);
}

glm::vec4 textureBilinear(const Texture& t, glm::vec2 uv, std::uint32_t level) {
  std::uint32_t l = std::min(level, t.levels - 1u);
  glm::vec2 st = uv * glm::vec2(glm::uvec2(sizeOfLevel(t, l))) - 0.5f;
  glm::vec2 cell = glm::floor(st);
  glm::vec2 f = st - cell;
  glm::ivec3 c(int(cell.x), int(cell.y), 0);
  glm::vec4 bottom = glm::mix(texel(t, c, l), texel(t, c + glm::ivec3(1, 0, 0), l), f.x);
  glm::vec4 top = glm::mix(texel(t, c + glm::ivec3(0, 1, 0), l), texel(t, c + glm::ivec3(1, 1, 0), l), f.x);
  return glm::mix(bottom, top, f.y);
}

glm::vec4 textureLod(const Texture& t, glm::vec2 uv, float lod) {
  float clamped = glm::clamp(lod, 0.0f, float(t.levels - 1u));
  float l0 = std::floor(clamped);
  glm::vec4 a = textureBilinear(t, uv, std::uint32_t(l0));
  if (clamped == l0) return a;
  return glm::mix(a, textureBilinear(t, uv, std::uint32_t(l0) + 1u), clamped - l0);
}

float textureLodFromDerivatives(const Texture& t, glm::vec2 duvdx, glm::vec2 duvdy) {
  glm::vec2 size(float(t.width), float(t.height));
  float footprint = std::max(glm::length(duvdx * size), glm::length(duvdy * size));
  return footprint > 1.0f ? std::log2(footprint) : 0.0f;
}

glm::vec4 textureTrilinear(const Texture& t, glm::vec2 uv, glm::vec2 duvdx, glm::vec2 duvdy) {
  return textureLod(t, uv, textureLodFromDerivatives(t, duvdx, duvdy));
}

glm::vec4 textureTrilinear(const Texture& t, glm::vec3 uvw, std::uint32_t level) {
  std::uint32_t l = std::min(level, t.levels - 1u);
  glm::vec3 st = uvw * glm::vec3(sizeOfLevel(t, l)) - 0.5f;
  glm::vec3 cell = glm::floor(st);
  glm::vec3 f = st - cell;
  glm::ivec3 c(cell);
  glm::vec4 plane[2];
  for (int z = 0; z < 2; ++z) {
    glm::vec4 bottom = glm::mix(texel(t, c + glm::ivec3(0, 0, z), l), texel(t, c + glm::ivec3(1, 0, z), l), f.x);
    glm::vec4 top = glm::mix(texel(t, c + glm::ivec3(0, 1, z), l), texel(t, c + glm::ivec3(1, 1, z), l), f.x);
    plane[z] = glm::mix(bottom, top, f.y);
  }
  return glm::mix(plane[0], plane[1], f.z);
}

ColorRange textureBounds(const TextureBounds& t, glm::vec2 uvLo, glm::vec2 uvHi, float maxLod) {
  // Unorm texels always lie in [0, 1]: the answer for boxes we cannot scan.
  const ColorRange everything{glm::vec4(0.0f), glm::vec4(1.0f)};
  const float reach = std::max({std::abs(uvLo.x), std::abs(uvLo.y), std::abs(uvHi.x), std::abs(uvHi.y)});
  if (!std::isfinite(reach + maxLod) || reach > kMaxBoundsUv || uvLo.x > uvHi.x || uvLo.y > uvHi.y) return everything;
  // Scan at a level L whose texels are as wide as the box (a handful of
  // reads) and no finer than any level a sample may read.
  const glm::vec2 extent = (uvHi - uvLo) * glm::vec2(float(t.width), float(t.height));
  const float boxLevel = std::ceil(std::log2(std::max(std::max(extent.x, extent.y), 1.0f)));
  const auto L = std::uint32_t(glm::clamp(std::max(boxLevel, std::ceil(maxLod)), 0.0f, float(t.levels - 1u)));
  const Texture minimum{t.texels, t.minBase, t.width, t.height, 1, t.levels, t.wrap};
  const Texture maximum{t.texels, t.maxBase, t.width, t.height, 1, t.levels, t.wrap};
  ColorRange range;
  for (std::uint32_t l = 0; l <= L; ++l) {
    const glm::vec2 size(float(levelSize(t.width, l)), float(levelSize(t.height, l)));
    const glm::ivec2 a(glm::floor(uvLo * size - 0.5f));
    const glm::ivec2 b = glm::ivec2(glm::floor(uvHi * size - 0.5f)) + 1;
    glm::ivec2 xs[2], ys[2];
    const int nx = blockSpans(a.x, b.x, t.width, l, L, t.wrap, xs);
    const int ny = blockSpans(a.y, b.y, t.height, l, L, t.wrap, ys);
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy)
        for (int y = ys[iy].x; y <= ys[iy].y; ++y)
          for (int x = xs[ix].x; x <= xs[ix].y; ++x) {
            range.lo = glm::min(range.lo, texel(minimum, {x, y, 0}, L));
            range.hi = glm::max(range.hi, texel(maximum, {x, y, 0}, L));
          }
  }
  return range;
}

}  // namespace openfab::gpu::reference
