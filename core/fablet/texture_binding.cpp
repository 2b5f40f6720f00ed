#include "core/fablet/texture_binding.h"

#include <cstring>

#include "core/common/error.h"
#include "core/gpu/texture_pyramid.h"
#include "core/image/image_file.h"

namespace openfab::fablet {
namespace {

// Matches OFL_WRAP_* in shaders/openfl/texture.glsl.
constexpr std::uint32_t kWrapRepeat = 0;
constexpr std::uint32_t kWrapClamp = 1;

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> texels;
};

// The image as packed RGBA8 (R in the low byte), bottom row first.
Image readRgba(const world::Texture& t, const std::string& where) {
  image::Image8 read;
  try {
    read = image::read8(t.path);
  } catch (const image::ImageError& e) {
    throw InputError(where, "cannot read texture " + t.path.string() + ": " + e.what());
  }
  const int w = read.header.width, h = read.header.height, c = read.header.channels;
  const std::vector<std::uint8_t>& pixels = read.pixels;
  Image image{static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h), std::vector<std::uint32_t>(std::size_t(w) * h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = pixels.data() + (std::size_t(h - 1 - y) * w + x) * c;
      // Grey images fill r, g and b; a missing alpha is opaque.
      const std::uint32_t r = p[0], g = c >= 3 ? p[1] : p[0], b = c >= 3 ? p[2] : p[0];
      const std::uint32_t a = c == 2 ? p[1] : c >= 4 ? p[3] : 255;
      image.texels[std::size_t(y) * w + x] = r | g << 8 | b << 16 | a << 24;
    }
  return image;
}

}  // namespace

void BoundTextures::writeDescriptors(std::vector<std::uint8_t>& uniformBytes) const {
  for (const auto& [offset, words] : descriptors) std::memcpy(uniformBytes.data() + offset, words.data(), sizeof words);
}

BoundTextures bindTextures(const nlohmann::json& reflection, nlohmann::json& values, const world::FabWorld& world,
                           const std::string& where) {
  BoundTextures bound;
  for (const auto& u : reflection.at("uniforms")) {
    const std::string kind = u.at("kind");
    if (kind != "texture2d" && kind != "texture3d") continue;
    const std::string name = u.at("name");
    const std::string field = where + " fablet uniform '" + name + "'";
    if (kind == "texture3d")
      throw InputError(field, "ImageTexture3D uniforms cannot be bound from the fab world (its textures are 2D images)");
    if (!values.contains(name)) throw InputError(field, "is not bound; give it the name of a texture of the fab world");
    const nlohmann::json v = values[name];
    values.erase(name);
    std::string textureName;
    std::uint32_t wrap = kWrapClamp;
    if (v.is_string()) {
      textureName = v;
    } else if (v.is_object() && v.contains("texture") && v["texture"].is_string()) {
      textureName = v["texture"];
      for (const auto& [key, unused] : v.items())
        if (key != "texture" && key != "wrap") throw InputError(field, "unknown key '" + key + "' (expected texture, wrap)");
      const std::string mode = v.value("wrap", "clamp");
      if (mode == "repeat") wrap = kWrapRepeat;
      else if (mode != "clamp") throw InputError(field, "wrap must be \"clamp\" or \"repeat\", got '" + mode + "'");
    } else {
      throw InputError(field, "expected a texture name or {\"texture\": name, \"wrap\": ...}, got " + v.dump());
    }
    const world::Texture* texture = nullptr;
    for (const auto& t : world.textures)
      if (t.name == textureName) texture = &t;
    if (!texture) throw InputError(field, "unknown texture '" + textureName + "'; declare it in the world's textures");

    const Image image = readRgba(*texture, field);
    const gpu::TexturePyramid pyramid =
        gpu::buildTexturePyramid(textureName.c_str(), image.width, image.height, 1, image.texels);
    bound.descriptors.push_back({u.at("offset").get<std::size_t>(),
                                 {static_cast<std::uint32_t>(bound.texels.size()), pyramid.width, pyramid.height,
                                  pyramid.levels, wrap}});
    bound.texels.insert(bound.texels.end(), pyramid.texels.begin(), pyramid.texels.end());
  }
  return bound;
}

}  // namespace openfab::fablet
