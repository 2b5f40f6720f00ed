#pragma once
// Surface attributes a shape gets from its fab world entry, for meshes whose
// files carry none (thesis §5.1: MagicPostcard reads `uv` and a per-face tag
// `face`). A shape's "attributes" object maps attribute names to rules:
//
//   "uv":   {"project": "xy"}        float2: planar projection over the
//                                    shape's bounding box, [0, 1] on each axis
//   "face": {"by_normal": [[0,0,1], [0,0,-1]], "otherwise": 2}
//                                    int: index of the first direction within
//                                    45 degrees of the face normal
//   "k":    {"value": 0.5}           float..float4: the same everywhere
//
// A rule replaces an attribute of the same name read from the mesh file.
// Everything is in the shape's own coordinates, before the object transform,
// so instances share their attributes.
#include <nlohmann/json.hpp>

#include "core/geometry/triangle_mesh.h"
#include "core/world/json_fields.h"

namespace openfab::world {

// Applies every rule of `rules` (a shape's "attributes" value) to `mesh`.
// Errors name the shape and the attribute.
void applyAttributeRules(const nlohmann::json& rules, const std::string& where, geometry::TriangleMesh& mesh);

}  // namespace openfab::world
