#pragma once
// C++ reference of shaders/openfl/math.glsl, operation for operation, so
// GPU results can be checked against it.
#include <glm/glm.hpp>

namespace openfab::gpu::reference {

inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kTwoPi = 6.28318530717959f;

inline float saturate(float x) { return glm::clamp(x, 0.0f, 1.0f); }

// A zero-width interval is a step at edge0, as in the GLSL.
inline float linearstep(float edge0, float edge1, float x) {
  if (edge0 == edge1) return x >= edge0 ? 1.0f : 0.0f;
  return saturate((x - edge0) / (edge1 - edge0));
}

inline float smootherstep(float edge0, float edge1, float x) {
  float t = linearstep(edge0, edge1, x);
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

inline float remap(float x, float fromLo, float fromHi, float toLo, float toHi) {
  return toLo + (x - fromLo) * (toHi - toLo) / (fromHi - fromLo);
}

// Schlick's rational form of Perlin's bias and gain.
inline float bias(float x, float b) { return x / ((1.0f / b - 2.0f) * (1.0f - x) + 1.0f); }
inline float gain(float x, float g) {
  return x < 0.5f ? bias(2.0f * x, g) * 0.5f : 1.0f - bias(2.0f - 2.0f * x, g) * 0.5f;
}

inline float luminance(glm::vec3 rgb) { return glm::dot(rgb, glm::vec3(0.2126f, 0.7152f, 0.0722f)); }

}  // namespace openfab::gpu::reference
