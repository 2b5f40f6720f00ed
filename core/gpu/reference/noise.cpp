#include "core/gpu/reference/noise.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/gpu/reference/hash.h"

namespace openfab::gpu::reference {
namespace {

using u32 = std::uint32_t;

template <class Vec>
Vec fade(Vec t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// The 12 cube-edge gradients of improved Perlin noise, padded to 16, picked
// by the hash's top bits. (The GLSL flips signs on the sign bit; negation
// is the same exact operation.)
float grad(u32 h, glm::vec3 d) {
  u32 k = h >> 28;
  float u = k < 8u ? d.x : d.y;
  float v = k < 4u ? d.y : (k == 12u || k == 14u ? d.x : d.z);
  return ((k & 1u) == 0u ? u : -u) + ((k & 2u) == 0u ? v : -v);
}

// Four diagonal and four axis gradients.
float grad(u32 h, glm::vec2 d) {
  u32 k = h >> 29;
  float sx = (k & 1u) == 0u ? 1.0f : -1.0f;
  float sy = (k & 2u) == 0u ? 1.0f : -1.0f;
  if (k < 4u) return sx * d.x + sy * d.y;
  return (k & 1u) == 0u ? sy * d.x : sy * d.y;
}

u32 latticeCoordinate(float floored) { return u32(int(floored)); }

// a + t (b - a), the form the 3D Perlin GLSL uses (one fused multiply-add).
float lerp(float a, float b, float t) { return a + t * (b - a); }

float simplexCorner(glm::ivec3 c, glm::vec3 d) {
  float t = 0.6f - glm::dot(d, d);
  if (t <= 0.0f) return 0.0f;
  t *= t;
  return t * t * grad(latticeHash(c), d);
}

float simplexCorner(glm::ivec2 c, glm::vec2 d) {
  float t = 0.5f - glm::dot(d, d);
  if (t <= 0.0f) return 0.0f;
  t *= t;
  return t * t * grad(latticeHash(c), d);
}

template <class Vec, class Term>
float fractal(Vec p, int octaves, float lacunarity, float gain, Term term) {
  float sum = 0.0f;
  float amplitude = 1.0f;
  int n = std::clamp(octaves, 0, kMaxOctaves);
  for (int i = 0; i < n; ++i) {
    sum += amplitude * term(perlin(p));
    p *= lacunarity;
    amplitude *= gain;
  }
  return sum;
}

float identity(float x) { return x; }
float magnitude(float x) { return std::abs(x); }

glm::vec3 worleyPoint(glm::ivec3 cell) {
  u32 hx = latticeHash(cell);
  u32 hy = hash(hx);
  u32 hz = hash(hy);
  return {hashToUnit(hx), hashToUnit(hy), hashToUnit(hz)};
}

glm::vec2 worleyPoint(glm::ivec2 cell) {
  u32 hx = latticeHash(cell);
  u32 hy = hash(hx);
  return {hashToUnit(hx), hashToUnit(hy)};
}

void keepNearest(glm::vec2& nearest, float d) {
  if (d < nearest.x) nearest = glm::vec2(d, nearest.x);
  else if (d < nearest.y) nearest.y = d;
}

// F1 and F2 over the 3^D cells around p, visited x fastest like the GLSL.
template <int D>
glm::vec2 worleyDistances(glm::vec<D, float> p) {
  const glm::vec<D, float> cell = glm::floor(p);
  const glm::vec<D, float> f = p - cell;
  const glm::vec<D, int> c(cell);
  glm::vec2 nearest(1e30f);
  const int cells = D == 3 ? 27 : 9;
  for (int i = 0; i < cells; ++i) {
    glm::vec<D, int> o;
    for (int axis = 0, rest = i; axis < D; ++axis, rest /= 3) o[axis] = rest % 3 - 1;
    const glm::vec<D, float> d = glm::vec<D, float>(o) + worleyPoint(c + o) - f;
    keepNearest(nearest, glm::dot(d, d));
  }
  return glm::sqrt(nearest);
}

}  // namespace

float perlin(glm::vec3 p) {
  glm::vec3 cell = glm::floor(p);
  glm::vec3 f = p - cell;
  // Per-axis lattice products for both neighbours, as in the GLSL.
  u32 x0 = latticeCoordinate(cell.x) * kLatticeX, x1 = x0 + kLatticeX;
  u32 y0 = latticeCoordinate(cell.y) * kLatticeY, y1 = y0 + kLatticeY;
  u32 z0 = latticeCoordinate(cell.z) * kLatticeZ, z1 = z0 + kLatticeZ;
  float n000 = grad(latticeFinish(x0 ^ y0 ^ z0), f);
  float n100 = grad(latticeFinish(x1 ^ y0 ^ z0), f - glm::vec3(1, 0, 0));
  float n010 = grad(latticeFinish(x0 ^ y1 ^ z0), f - glm::vec3(0, 1, 0));
  float n110 = grad(latticeFinish(x1 ^ y1 ^ z0), f - glm::vec3(1, 1, 0));
  float n001 = grad(latticeFinish(x0 ^ y0 ^ z1), f - glm::vec3(0, 0, 1));
  float n101 = grad(latticeFinish(x1 ^ y0 ^ z1), f - glm::vec3(1, 0, 1));
  float n011 = grad(latticeFinish(x0 ^ y1 ^ z1), f - glm::vec3(0, 1, 1));
  float n111 = grad(latticeFinish(x1 ^ y1 ^ z1), f - glm::vec3(1, 1, 1));
  glm::vec3 w = fade(f);
  float x00 = lerp(n000, n100, w.x);
  float x10 = lerp(n010, n110, w.x);
  float x01 = lerp(n001, n101, w.x);
  float x11 = lerp(n011, n111, w.x);
  return lerp(lerp(x00, x10, w.y), lerp(x01, x11, w.y), w.z);
}

float perlin(glm::vec2 p) {
  glm::vec2 cell = glm::floor(p);
  glm::vec2 f = p - cell;
  u32 x0 = latticeCoordinate(cell.x) * kLatticeX, x1 = x0 + kLatticeX;
  u32 y0 = latticeCoordinate(cell.y) * kLatticeY, y1 = y0 + kLatticeY;
  float n00 = grad(latticeFinish(x0 ^ y0), f);
  float n10 = grad(latticeFinish(x1 ^ y0), f - glm::vec2(1, 0));
  float n01 = grad(latticeFinish(x0 ^ y1), f - glm::vec2(0, 1));
  float n11 = grad(latticeFinish(x1 ^ y1), f - glm::vec2(1, 1));
  glm::vec2 w = fade(f);
  return glm::mix(glm::mix(n00, n10, w.x), glm::mix(n01, n11, w.x), w.y);
}

float simplex(glm::vec3 p) {
  constexpr float F3 = 1.0f / 3.0f;
  constexpr float G3 = 1.0f / 6.0f;
  glm::vec3 cell = glm::floor(p + (p.x + p.y + p.z) * F3);
  glm::vec3 x0 = p - (cell - (cell.x + cell.y + cell.z) * G3);
  glm::ivec3 i1, i2;
  if (x0.x >= x0.y) {
    if (x0.y >= x0.z) { i1 = {1, 0, 0}; i2 = {1, 1, 0}; }
    else if (x0.x >= x0.z) { i1 = {1, 0, 0}; i2 = {1, 0, 1}; }
    else { i1 = {0, 0, 1}; i2 = {1, 0, 1}; }
  } else {
    if (x0.y < x0.z) { i1 = {0, 0, 1}; i2 = {0, 1, 1}; }
    else if (x0.x < x0.z) { i1 = {0, 1, 0}; i2 = {0, 1, 1}; }
    else { i1 = {0, 1, 0}; i2 = {1, 1, 0}; }
  }
  glm::ivec3 c(cell);
  float n = simplexCorner(c, x0);
  n += simplexCorner(c + i1, x0 - glm::vec3(i1) + G3);
  n += simplexCorner(c + i2, x0 - glm::vec3(i2) + 2.0f * G3);
  n += simplexCorner(c + glm::ivec3(1), x0 - 1.0f + 3.0f * G3);
  return 32.0f * n;
}

float simplex(glm::vec2 p) {
  constexpr float F2 = 0.366025403784439f;
  constexpr float G2 = 0.211324865405187f;
  glm::vec2 cell = glm::floor(p + (p.x + p.y) * F2);
  glm::vec2 x0 = p - (cell - (cell.x + cell.y) * G2);
  glm::ivec2 i1 = x0.x > x0.y ? glm::ivec2(1, 0) : glm::ivec2(0, 1);
  glm::ivec2 c(cell);
  float n = simplexCorner(c, x0);
  n += simplexCorner(c + i1, x0 - glm::vec2(i1) + G2);
  n += simplexCorner(c + glm::ivec2(1), x0 - 1.0f + 2.0f * G2);
  return 70.0f * n;
}

float fbm(glm::vec3 p, int octaves, float lacunarity, float gain) {
  return fractal(p, octaves, lacunarity, gain, identity);
}
float fbm(glm::vec2 p, int octaves, float lacunarity, float gain) {
  return fractal(p, octaves, lacunarity, gain, identity);
}
float turbulence(glm::vec3 p, int octaves, float lacunarity, float gain) {
  return fractal(p, octaves, lacunarity, gain, magnitude);
}
float turbulence(glm::vec2 p, int octaves, float lacunarity, float gain) {
  return fractal(p, octaves, lacunarity, gain, magnitude);
}

glm::vec2 worley(glm::vec3 p) { return worleyDistances(p); }
glm::vec2 worley(glm::vec2 p) { return worleyDistances(p); }

}  // namespace openfab::gpu::reference
