// OpenFL standard library: constants and small math helpers.
// Mirrored in C++ by core/gpu/reference/math.h; keep the two in step.
#ifndef OFL_MATH_GLSL
#define OFL_MATH_GLSL

const float OFL_PI = 3.14159265358979;
const float OFL_TWO_PI = 6.28318530717959;

float ofl_saturate(float x) { return clamp(x, 0.0, 1.0); }
vec2 ofl_saturate(vec2 x) { return clamp(x, vec2(0.0), vec2(1.0)); }
vec3 ofl_saturate(vec3 x) { return clamp(x, vec3(0.0), vec3(1.0)); }
vec4 ofl_saturate(vec4 x) { return clamp(x, vec4(0.0), vec4(1.0)); }

// A zero-width interval is a step at edge0, so callers never divide by zero.
float ofl_linearstep(float edge0, float edge1, float x) {
  if (edge0 == edge1) return x >= edge0 ? 1.0 : 0.0;
  return ofl_saturate((x - edge0) / (edge1 - edge0));
}

float ofl_smootherstep(float edge0, float edge1, float x) {
  float t = ofl_linearstep(edge0, edge1, x);
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

float ofl_remap(float x, float fromLo, float fromHi, float toLo, float toHi) {
  return toLo + (x - fromLo) * (toHi - toLo) / (fromHi - fromLo);
}

// Perlin's bias and gain (Perlin & Hoffert 1989), in Schlick's rational
// form, which needs no pow and so agrees closely between GPU and CPU.
float ofl_bias(float x, float b) { return x / ((1.0 / b - 2.0) * (1.0 - x) + 1.0); }
float ofl_gain(float x, float g) {
  return x < 0.5 ? ofl_bias(2.0 * x, g) * 0.5 : 1.0 - ofl_bias(2.0 - 2.0 * x, g) * 0.5;
}

float ofl_luminance(vec3 rgb) { return dot(rgb, vec3(0.2126, 0.7152, 0.0722)); }

// (n / d, n % d) without integer division, which SIMD CPU drivers
// (lavapipe) run one lane at a time: divide in float, then correct the
// quotient by one step. Exact for n < 2^31, d < 2^24 and n / d < 2^22.
uvec2 ofl_divmod(uint n, uint d) {
  uint q = uint(float(n) / float(d));
  int r = int(n - q * d);
  if (r < 0) {
    q -= 1u;
    r += int(d);
  } else if (r >= int(d)) {
    q += 1u;
    r -= int(d);
  }
  return uvec2(q, uint(r));
}

// Grid coordinate of a linear voxel index, x fastest, then y, then z.
uvec3 ofl_voxel_coordinate(uint index, uvec3 size) {
  uvec2 row = ofl_divmod(index, size.x);
  uvec2 layer = ofl_divmod(row.x, size.y);
  return uvec3(row.y, layer.y, layer.x);
}

#endif
