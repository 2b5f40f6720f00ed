#pragma once
// C++ reference of shaders/openfl/noise.glsl: improved Perlin, simplex,
// fBm, turbulence and Worley noise, computed in float exactly as the GLSL
// does, for tests and for CPU-side evaluation of the same fields.
#include <glm/glm.hpp>

namespace openfab::gpu::reference {

inline constexpr int kMaxOctaves = 16;

float perlin(glm::vec3 p);
float perlin(glm::vec2 p);
float simplex(glm::vec3 p);
float simplex(glm::vec2 p);
float fbm(glm::vec3 p, int octaves, float lacunarity, float gain);
float fbm(glm::vec2 p, int octaves, float lacunarity, float gain);
float turbulence(glm::vec3 p, int octaves, float lacunarity, float gain);
float turbulence(glm::vec2 p, int octaves, float lacunarity, float gain);
// (F1, F2): distances to the nearest and second-nearest cell feature points.
glm::vec2 worley(glm::vec3 p);
glm::vec2 worley(glm::vec2 p);

}  // namespace openfab::gpu::reference
