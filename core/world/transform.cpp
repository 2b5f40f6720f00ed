#include "core/world/transform.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace openfab::world {
namespace {

glm::dvec3 vec3Field(const JsonFields& t, const std::string& key, double fallback) {
  if (!t.has(key)) return glm::dvec3(fallback);
  const auto& v = t.at(key);
  if (v.is_number()) return glm::dvec3(t.number(key));
  auto n = t.numbers(key, 3, 3);
  return {n[0], n[1], n[2]};
}

geometry::Box3 transformedBounds(const geometry::TriangleMesh& shape, const glm::dmat4& m) {
  geometry::Box3 out;
  for (const auto& p : shape.positions) out.extend(glm::dvec3(m * glm::dvec4(p, 1.0)));
  return out;
}

}  // namespace

glm::dmat4 composeTransform(const glm::dvec3& scale, const glm::dvec3& rotateDeg, const glm::dvec3& translate) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  m = glm::rotate(m, glm::radians(rotateDeg.z), glm::dvec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(rotateDeg.y), glm::dvec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(rotateDeg.x), glm::dvec3(1, 0, 0));
  return glm::scale(m, scale);
}

glm::dmat4 parseTransform(const nlohmann::json& value, const geometry::TriangleMesh& shape, const JsonFields& owner) {
  JsonFields t(value, owner.where() + " transform");
  t.allowOnly({"matrix", "translate", "rotate_deg", "scale", "fit_height_mm", "place_at"});
  if (t.has("matrix")) {
    if (t.has("translate") || t.has("rotate_deg") || t.has("scale") || t.has("fit_height_mm"))
      t.fail("matrix", "cannot be combined with translate/rotate_deg/scale/fit_height_mm");
    auto n = t.numbers("matrix", 16, 16);
    glm::dmat4 m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = n[r * 4 + c];  // written row-major
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
      t.fail("matrix", "last row must be 0 0 0 1 (affine transforms only)");
    if (std::abs(glm::determinant(glm::dmat3(m))) < 1e-12) t.fail("matrix", "is singular");
    return m;
  }
  glm::dvec3 scale = vec3Field(t, "scale", 1.0);
  for (int a = 0; a < 3; ++a)
    if (!(scale[a] > 0)) t.fail("scale", "must be positive (mirroring is not supported)");
  if (t.has("fit_height_mm")) {
    const double height = t.number("fit_height_mm");
    if (!(height > 0)) t.fail("fit_height_mm", "must be positive");
    const double h = transformedBounds(shape, composeTransform(scale, vec3Field(t, "rotate_deg", 0), {})).size().z;
    if (!(h > 0)) t.fail("fit_height_mm", "the shape is flat along z");
    scale *= height / h;
  }
  const glm::dvec3 rotate = vec3Field(t, "rotate_deg", 0.0);
  glm::dvec3 translate = vec3Field(t, "translate", 0.0);
  if (t.has("place_at")) {
    // Centre the transformed shape at (x, y) with its lowest point on the
    // plate; "translate" then moves it from there.
    auto xy = t.numbers("place_at", 2, 2);
    const auto b = transformedBounds(shape, composeTransform(scale, rotate, {}));
    translate += glm::dvec3(xy[0] - 0.5 * (b.lo.x + b.hi.x), xy[1] - 0.5 * (b.lo.y + b.hi.y), -b.lo.z);
  }
  return composeTransform(scale, rotate, translate);
}

}  // namespace openfab::world
