#pragma once
// C++ reference of shaders/openfl/texture.glsl: bilinear and trilinear
// (mip) sampling of RGBA8 pyramids laid out as core/gpu/texture_pyramid.h
// builds them.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace openfab::gpu::reference {

// Values match the GLSL OFL_WRAP_* constants.
enum class Wrap : std::uint32_t { Repeat = 0, Clamp = 1 };

// A texture inside a texel array; depth 1 for 2D textures.
struct Texture {
  std::span<const std::uint32_t> texels;
  std::uint32_t base = 0;
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  std::uint32_t depth = 1;
  std::uint32_t levels = 1;
  Wrap wrap = Wrap::Repeat;
};

glm::vec4 texel(const Texture& t, glm::ivec3 texel, std::uint32_t level);
glm::vec4 textureBilinear(const Texture& t, glm::vec2 uv, std::uint32_t level);
glm::vec4 textureLod(const Texture& t, glm::vec2 uv, float lod);
float textureLodFromDerivatives(const Texture& t, glm::vec2 duvdx, glm::vec2 duvdy);
glm::vec4 textureTrilinear(const Texture& t, glm::vec2 uv, glm::vec2 duvdx, glm::vec2 duvdy);
// 3D textures: trilinear within one level.
glm::vec4 textureTrilinear(const Texture& t, glm::vec3 uvw, std::uint32_t level);

// A 2D texture's Min and Max pyramids (PyramidFilter::Min / Max) in a texel
// array, for interval evaluation of fablets.
struct TextureBounds {
  std::span<const std::uint32_t> texels;
  std::uint32_t minBase = 0;
  std::uint32_t maxBase = 0;
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  std::uint32_t levels = 1;
  Wrap wrap = Wrap::Repeat;
};

struct ColorRange {
  glm::vec4 lo{1.0f};
  glm::vec4 hi{0.0f};
};

// Per-channel bounds of every value textureBilinear / textureLod /
// textureTrilinear of the Box pyramid can return for uv in [uvLo, uvHi] at
// a level of detail <= maxLod (thesis §6.1: texture samples in the interval
// surface phase are bounded by min-max mip levels).
ColorRange textureBounds(const TextureBounds& t, glm::vec2 uvLo, glm::vec2 uvHi, float maxLod);

}  // namespace openfab::gpu::reference
