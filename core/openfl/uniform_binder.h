#pragma once
// Fills a compiled fablet's std140 uniform buffer from the values an
// object's binding in the fab world gives, using only reflection (the
// staged-compilation half that needs no compiler). Every uniform must be
// bound exactly once; a missing, unknown or mistyped value is an InputError
// naming the fablet and the uniform.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace openfab::openfl {

// Palette slot (1..64) of a printer material name; null when unknown.
using MaterialSlotOf = std::function<std::optional<int>(const std::string& name)>;

// `values` maps uniform names to JSON values: numbers or arrays of numbers
// (vectors, matrices as columns, arrays), objects for structs, material
// names for Material. Textures are not in `values`: the GPU runtime writes
// their descriptors (reflection "textures") itself.
std::vector<std::uint8_t> packUniforms(const nlohmann::json& reflection, const nlohmann::json& values,
                                       const MaterialSlotOf& materialSlot);

}  // namespace openfab::openfl
