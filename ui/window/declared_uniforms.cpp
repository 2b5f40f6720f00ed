#include "ui/window/declared_uniforms.h"

#include <algorithm>

namespace openfab::ui {
namespace {

// "float" -> (f, 1), "vec3" -> (f, 3), "ivec2" -> (i, 2), "bool" -> (b, 1);
// false for matrices, structs and arrays.
bool numberShape(const std::string& type, char& scalar, int& components) {
  static const std::pair<const char*, char> scalars[] = {{"float", 'f'}, {"int", 'i'}, {"uint", 'u'}, {"bool", 'b'}};
  for (const auto& [name, kind] : scalars)
    if (type == name) return scalar = kind, components = 1, true;
  static const std::pair<const char*, char> vectors[] = {{"vec", 'f'}, {"ivec", 'i'}, {"uvec", 'u'}, {"bvec", 'b'}};
  for (const auto& [prefix, kind] : vectors) {
    const std::string p = prefix;
    if (type.size() == p.size() + 1 && type.compare(0, p.size(), p) == 0 && type.back() >= '2' && type.back() <= '4')
      return scalar = kind, components = type.back() - '0', true;
  }
  return false;
}

}  // namespace

nlohmann::json DeclaredUniform::initialValue(const world::FabWorld& world) const {
  switch (kind) {
    case Kind::Material:
      return world.printer.materials.empty() ? nlohmann::json("") : nlohmann::json(world.printer.materials[0].name);
    case Kind::Texture:
      return world.textures.empty() ? nlohmann::json("") : nlohmann::json(world.textures[0].name);
    case Kind::Number: {
      const nlohmann::json zero = scalar == 'b' ? nlohmann::json(false) : scalar == 'f' ? nlohmann::json(0.0) : nlohmann::json(0);
      if (components == 1) return zero;
      return nlohmann::json(std::vector<nlohmann::json>(components, zero));
    }
    case Kind::Other:
      break;
  }
  return nullptr;
}

std::vector<DeclaredUniform> declaredUniforms(const nlohmann::json& reflection) {
  std::vector<DeclaredUniform> out;
  for (const auto& u : reflection.at("uniforms")) {
    DeclaredUniform d;
    d.name = u.at("name").get<std::string>();
    d.type = u.at("type").get<std::string>();
    const std::string kind = u.at("kind").get<std::string>();
    if (kind == "material")
      d.kind = DeclaredUniform::Kind::Material;
    else if (kind == "texture2d" || kind == "texture3d")
      d.kind = DeclaredUniform::Kind::Texture;
    else if (numberShape(d.type, d.scalar, d.components))
      d.kind = DeclaredUniform::Kind::Number;
    out.push_back(d);
  }
  return out;
}

std::vector<DeclaredUniform> inferredUniforms(const nlohmann::json& values, const world::FabWorld& world) {
  std::vector<DeclaredUniform> out;
  if (!values.is_object()) return out;
  for (const auto& [name, v] : values.items()) {
    DeclaredUniform d;
    d.name = name;
    if (v.is_number()) {
      d.kind = DeclaredUniform::Kind::Number, d.type = "float", d.components = 1;
    } else if (v.is_array() && v.size() >= 2 && v.size() <= 4 &&
               std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); })) {
      d.kind = DeclaredUniform::Kind::Number, d.components = int(v.size());
      d.type = "vec" + std::to_string(v.size());
    } else if (v.is_string()) {
      const std::string s = v.get<std::string>();
      const auto& ms = world.printer.materials;
      const auto& ts = world.textures;
      if (std::any_of(ms.begin(), ms.end(), [&](const auto& m) { return m.name == s; }))
        d.kind = DeclaredUniform::Kind::Material, d.type = "Material";
      else if (std::any_of(ts.begin(), ts.end(), [&](const auto& t) { return t.name == s; }))
        d.kind = DeclaredUniform::Kind::Texture, d.type = "Texture";
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace openfab::ui
