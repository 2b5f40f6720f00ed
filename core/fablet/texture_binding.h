#pragma once
// Binds a fablet's texture uniforms to the fab world's textures: reads each
// image with OpenImageIO, builds its mip pyramid (core/gpu/texture_pyramid.h)
// and lays all pyramids into one texel buffer, writing each uniform's
// OflTexture2D descriptor (base, width, height, levels, wrap) into the
// packed uniform buffer.
//
// In the object's fablet binding a texture uniform is the texture's name,
// or {"texture": name, "wrap": "clamp" | "repeat"}. The default is clamp:
// images on a part (a postcard, a label) should not bleed their opposite
// edge into the border, which repeat does under bilinear filtering.
// Image row 0 is the top; texture coordinate v = 0 is the bottom row, the
// convention of OBJ texture coordinates.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/world/fab_world.h"

namespace openfab::fablet {

struct BoundTextures {
  std::vector<std::uint32_t> texels;
  // Uniform buffer offset and OflTexture2D words of each texture uniform.
  std::vector<std::pair<std::size_t, std::array<std::uint32_t, 5>>> descriptors;

  void writeDescriptors(std::vector<std::uint8_t>& uniformBytes) const;
};

// Removes the texture uniforms from `values` (so the rest can go to
// openfl::packUniforms) and loads their textures. Errors name `where` (the
// object) and the uniform.
BoundTextures bindTextures(const nlohmann::json& reflection, nlohmann::json& values, const world::FabWorld& world,
                           const std::string& where);

}  // namespace openfab::fablet
