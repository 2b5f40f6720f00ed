#pragma once
// Reads a PropertyField from JSON, so a fab world can grade an object's
// material without a fablet:
//
//   { "property": "youngs_modulus", "soft": 7.79e5, "hard": 2.31e8,
//     "features": [
//       { "type": "point", "at": [0, 0, 0], "coreRadius": 1, "boundaryRadius": 2,
//         "transition": "smoothstep" },
//       { "type": "axis", "point": [0, 0, 0], "direction": [0, 0, 1], ... },
//       { "type": "plane", "point": [0, 0, 0], "normal": [1, 0, 0], ... },
//       { "type": "segment", "from": [0, 0, 0], "to": [5, 0, 0], ... } ] }
//
// "transition" is "linear" (default), "smoothstep",
// {"type": "exponential", "sharpness": 4} or
// {"type": "curve", "points": [[0, 1], [0.3, 0.8], [1, 0]]}.
// Positions are in millimetres. Errors are InputErrors naming the field,
// e.g. "world.fab: object 'bar' field: features[1]: field 'coreRadius': ...".
#include <string>

#include <nlohmann/json.hpp>

#include "core/material/property_field.h"

namespace openfab::material {

PropertyField fromJson(const nlohmann::json& json, const std::string& where);

}  // namespace openfab::material
