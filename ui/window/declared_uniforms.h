#pragma once
// The uniforms a fablet declares, as the World panel offers them: every
// uniform of the fablet's interface gets an editor whether or not the fab
// world sets it, typed by the declaration (a material picker for a
// Material, spin boxes for a vec3). Without a build (the fablet does not
// compile) the world's values stand in, typed by their JSON.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/world/fab_world.h"

namespace openfab::ui {

struct DeclaredUniform {
  enum class Kind { Material, Texture, Number, Other };
  std::string name;
  std::string type;  // the OpenFL type ("float", "vec3", "Material", ...)
  Kind kind = Kind::Other;
  // Number: the scalar ('f' float, 'i' int, 'u' uint, 'b' bool) and how
  // many components (1 for a scalar, n for a vecn).
  char scalar = 'f';
  int components = 0;

  bool operator==(const DeclaredUniform&) const = default;
  // The value an unset uniform starts from: zeros, false, or the first
  // material or texture of the world.
  nlohmann::json initialValue(const world::FabWorld& world) const;
};

// From a compiled fablet's reflection ("uniforms"), in declaration order.
std::vector<DeclaredUniform> declaredUniforms(const nlohmann::json& reflection);

// From the world's values alone: numbers and number arrays, and names that
// are a printer material or a texture of the world.
std::vector<DeclaredUniform> inferredUniforms(const nlohmann::json& values, const world::FabWorld& world);

}  // namespace openfab::ui
