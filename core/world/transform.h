#pragma once
// Object transforms in the fab world: either a 4x4 matrix, or
// scale -> rotate (x, then y, then z, degrees) -> translate, optionally
// preceded by fitting the shape to a height and followed by placing it on
// the build plate. See docs/fab-format.md.
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "core/geometry/triangle_mesh.h"
#include "core/world/json_fields.h"

namespace openfab::world {

// `shape` is needed by "fit_height_mm" and "place_at", which measure the
// transformed mesh exactly (not its rotated bounding box).
glm::dmat4 parseTransform(const nlohmann::json& value, const geometry::TriangleMesh& shape, const JsonFields& owner);

glm::dmat4 composeTransform(const glm::dvec3& scale, const glm::dvec3& rotateDeg, const glm::dvec3& translate);

}  // namespace openfab::world
