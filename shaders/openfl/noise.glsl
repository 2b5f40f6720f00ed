// OpenFL standard library: lattice noises (improved Perlin, simplex), their
// fractal sums, and Worley cellular noise. Lattice gradients and feature
// points come from integer hashes (hash.glsl), so there are no tables to
// bind and the results match core/gpu/reference/noise.h.
#ifndef OFL_NOISE_GLSL
#define OFL_NOISE_GLSL
// For [[unroll]] on the fractal loops, below.
#extension GL_EXT_control_flow_attributes : enable

#include "hash.glsl"

// Bounds fractal loops, so a fablet cannot ask for unbounded work.
const int OFL_MAX_OCTAVES = 16;

// Perlin's quintic fade: C2-continuous across cell faces.
vec3 oflp_fade(vec3 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
vec2 oflp_fade(vec2 t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// The 12 cube-edge gradients of improved Perlin noise (Perlin 2002), with
// the 16-entry padding (12..15 repeat four of them) of his reference code,
// chosen by the hash's top four bits.
float oflp_grad(uint h, vec3 d) {
  // k = h >> 28 without the shift: k < 8, k < 4 and k in {12, 14} read
  // straight off the top bits.
  float u = h < 0x80000000u ? d.x : d.y;
  float v = h < 0x40000000u ? d.y : ((h & 0xd0000000u) == 0xc0000000u ? d.x : d.z);
  // Bits 28 and 29 (k's low bits) flip the signs, moved onto the sign bit.
  return uintBitsToFloat(floatBitsToUint(u) ^ ((h << 3) & 0x80000000u)) +
         uintBitsToFloat(floatBitsToUint(v) ^ ((h << 2) & 0x80000000u));
}

// Eight 2D gradients: the four diagonals and the four axis directions.
float oflp_grad(uint h, vec2 d) {
  uint k = h >> 29;
  float sx = (k & 1u) == 0u ? 1.0 : -1.0;
  float sy = (k & 2u) == 0u ? 1.0 : -1.0;
  if (k < 4u) return sx * d.x + sy * d.y;
  return (k & 1u) == 0u ? sy * d.x : sy * d.y;
}

// a + t (b - a): a few percent faster than mix() on lavapipe (measured).
float oflp_lerp(float a, float b, float t) { return a + t * (b - a); }

float ofl_perlin(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  uvec3 c = uvec3(ivec3(cell));
  // Per-axis lattice products for both neighbours (see ofl_lattice_hash).
  uint x0 = c.x * OFLP_LATTICE_X, x1 = x0 + OFLP_LATTICE_X;
  uint y0 = c.y * OFLP_LATTICE_Y, y1 = y0 + OFLP_LATTICE_Y;
  uint z0 = c.z * OFLP_LATTICE_Z, z1 = z0 + OFLP_LATTICE_Z;
  float n000 = oflp_grad(ofl_lattice_finish(x0 ^ y0 ^ z0), f);
  float n100 = oflp_grad(ofl_lattice_finish(x1 ^ y0 ^ z0), f - vec3(1.0, 0.0, 0.0));
  float n010 = oflp_grad(ofl_lattice_finish(x0 ^ y1 ^ z0), f - vec3(0.0, 1.0, 0.0));
  float n110 = oflp_grad(ofl_lattice_finish(x1 ^ y1 ^ z0), f - vec3(1.0, 1.0, 0.0));
  float n001 = oflp_grad(ofl_lattice_finish(x0 ^ y0 ^ z1), f - vec3(0.0, 0.0, 1.0));
  float n101 = oflp_grad(ofl_lattice_finish(x1 ^ y0 ^ z1), f - vec3(1.0, 0.0, 1.0));
  float n011 = oflp_grad(ofl_lattice_finish(x0 ^ y1 ^ z1), f - vec3(0.0, 1.0, 1.0));
  float n111 = oflp_grad(ofl_lattice_finish(x1 ^ y1 ^ z1), f - vec3(1.0, 1.0, 1.0));
  vec3 w = oflp_fade(f);
  float x00 = oflp_lerp(n000, n100, w.x);
  float x10 = oflp_lerp(n010, n110, w.x);
  float x01 = oflp_lerp(n001, n101, w.x);
  float x11 = oflp_lerp(n011, n111, w.x);
  return oflp_lerp(oflp_lerp(x00, x10, w.y), oflp_lerp(x01, x11, w.y), w.z);
}

float ofl_perlin(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  uvec2 c = uvec2(ivec2(cell));
  uint x0 = c.x * OFLP_LATTICE_X, x1 = x0 + OFLP_LATTICE_X;
  uint y0 = c.y * OFLP_LATTICE_Y, y1 = y0 + OFLP_LATTICE_Y;
  float n00 = oflp_grad(ofl_lattice_finish(x0 ^ y0), f);
  float n10 = oflp_grad(ofl_lattice_finish(x1 ^ y0), f - vec2(1.0, 0.0));
  float n01 = oflp_grad(ofl_lattice_finish(x0 ^ y1), f - vec2(0.0, 1.0));
  float n11 = oflp_grad(ofl_lattice_finish(x1 ^ y1), f - vec2(1.0, 1.0));
  vec2 w = oflp_fade(f);
  return mix(mix(n00, n10, w.x), mix(n01, n11, w.x), w.y);
}

// One simplex corner's radially attenuated gradient (Gustavson 2005).
float oflp_simplex_corner(ivec3 c, vec3 d) {
  float t = 0.6 - dot(d, d);
  if (t <= 0.0) return 0.0;
  t *= t;
  return t * t * oflp_grad(ofl_lattice_hash(c), d);
}

float oflp_simplex_corner(ivec2 c, vec2 d) {
  float t = 0.5 - dot(d, d);
  if (t <= 0.0) return 0.0;
  t *= t;
  return t * t * oflp_grad(ofl_lattice_hash(c), d);
}

float ofl_simplex(vec3 p) {
  const float F3 = 1.0 / 3.0;
  const float G3 = 1.0 / 6.0;
  vec3 cell = floor(p + (p.x + p.y + p.z) * F3);
  vec3 x0 = p - (cell - (cell.x + cell.y + cell.z) * G3);
  // The simplex containing x0 is found by ranking its coordinates.
  ivec3 i1;
  ivec3 i2;
  if (x0.x >= x0.y) {
    if (x0.y >= x0.z) { i1 = ivec3(1, 0, 0); i2 = ivec3(1, 1, 0); }
    else if (x0.x >= x0.z) { i1 = ivec3(1, 0, 0); i2 = ivec3(1, 0, 1); }
    else { i1 = ivec3(0, 0, 1); i2 = ivec3(1, 0, 1); }
  } else {
    if (x0.y < x0.z) { i1 = ivec3(0, 0, 1); i2 = ivec3(0, 1, 1); }
    else if (x0.x < x0.z) { i1 = ivec3(0, 1, 0); i2 = ivec3(0, 1, 1); }
    else { i1 = ivec3(0, 1, 0); i2 = ivec3(1, 1, 0); }
  }
  ivec3 c = ivec3(cell);
  float n = oflp_simplex_corner(c, x0);
  n += oflp_simplex_corner(c + i1, x0 - vec3(i1) + G3);
  n += oflp_simplex_corner(c + i2, x0 - vec3(i2) + 2.0 * G3);
  n += oflp_simplex_corner(c + ivec3(1), x0 - 1.0 + 3.0 * G3);
  return 32.0 * n;
}

float ofl_simplex(vec2 p) {
  const float F2 = 0.366025403784439;  // (sqrt(3) - 1) / 2
  const float G2 = 0.211324865405187;  // (3 - sqrt(3)) / 6
  vec2 cell = floor(p + (p.x + p.y) * F2);
  vec2 x0 = p - (cell - (cell.x + cell.y) * G2);
  ivec2 i1 = x0.x > x0.y ? ivec2(1, 0) : ivec2(0, 1);
  ivec2 c = ivec2(cell);
  float n = oflp_simplex_corner(c, x0);
  n += oflp_simplex_corner(c + i1, x0 - vec2(i1) + G2);
  n += oflp_simplex_corner(c + ivec2(1), x0 - 1.0 + 2.0 * G2);
  return 70.0 * n;
}

// Fractal sums of Perlin octaves. One macro defines all four overloads so
// their loops cannot drift apart; TERM is applied to each octave (+ or abs).
// `precise` keeps the octave position an exact running product: otherwise
// the driver may fold unrolled p * l * l into p * (l * l), whose different
// rounding at large coordinates moves the lattice cell and breaks
// agreement with the CPU reference. [[unroll]] asks lavapipe to unroll
// the loop when the octave count is a constant, as fablets write it: the
// amber's 4-octave fbm on a 3-inch armadillo rendered in 6.8-6.9 s with it
// and 7.4-7.6 s without. Unrolled, the driver contracts some of the
// octaves' arithmetic differently, so 4-octave sums move in their last
// bits (well within the reference tests' 8 ulp); the 3-octave sums of the
// marble samples kept their bytes. A count from a uniform still loops.
#define OFLP_DEFINE_FRACTAL(NAME, VEC, TERM)                               \
  float NAME(VEC p, int octaves, float lacunarity, float gain) {           \
    precise VEC q = p;                                                     \
    float sum = 0.0;                                                       \
    float amplitude = 1.0;                                                 \
    int n = clamp(octaves, 0, OFL_MAX_OCTAVES);                            \
    [[unroll]] for (int i = 0; i < n; ++i) {                               \
      sum += amplitude * TERM(ofl_perlin(q));                              \
      q = q * lacunarity;                                                  \
      amplitude *= gain;                                                   \
    }                                                                      \
    return sum;                                                            \
  }
OFLP_DEFINE_FRACTAL(ofl_fbm, vec3, +)
OFLP_DEFINE_FRACTAL(ofl_fbm, vec2, +)
OFLP_DEFINE_FRACTAL(ofl_turbulence, vec3, abs)
OFLP_DEFINE_FRACTAL(ofl_turbulence, vec2, abs)

// Feature point of a Worley cell: hashed offset inside the unit cell.
vec3 oflp_worley_point(ivec3 cell) {
  uint hx = ofl_lattice_hash(cell);
  uint hy = ofl_hash(hx);
  uint hz = ofl_hash(hy);
  return vec3(ofl_hash_to_unit(hx), ofl_hash_to_unit(hy), ofl_hash_to_unit(hz));
}

vec2 oflp_worley_point(ivec2 cell) {
  uint hx = ofl_lattice_hash(cell);
  uint hy = ofl_hash(hx);
  return vec2(ofl_hash_to_unit(hx), ofl_hash_to_unit(hy));
}

// Keeps the two smallest squared distances seen so far.
void oflp_worley_keep(inout vec2 nearest, float d) {
  if (d < nearest.x) nearest = vec2(d, nearest.x);
  else if (d < nearest.y) nearest.y = d;
}

vec2 ofl_worley(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell);
  vec2 nearest = vec2(1e30);
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) {
        ivec3 o = ivec3(x, y, z);
        vec3 d = vec3(o) + oflp_worley_point(c + o) - f;
        oflp_worley_keep(nearest, dot(d, d));
      }
  return sqrt(nearest);
}

vec2 ofl_worley(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  ivec2 c = ivec2(cell);
  vec2 nearest = vec2(1e30);
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x) {
      ivec2 o = ivec2(x, y);
      vec2 d = vec2(o) + oflp_worley_point(c + o) - f;
      oflp_worley_keep(nearest, dot(d, d));
    }
  return sqrt(nearest);
}

#endif
