#include "core/geometry/triangle_mesh.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace openfab::geometry {

void Box3::extend(const glm::dvec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Box3::extend(const Box3& b) {
  if (b.empty()) return;
  extend(b.lo);
  extend(b.hi);
}

const CornerAttribute* TriangleMesh::findAttribute(const std::string& name) const {
  for (const auto& a : attributes)
    if (a.name == name) return &a;
  return nullptr;
}

Box3 TriangleMesh::bounds() const {
  Box3 box;
  for (const auto& t : triangles)
    for (std::uint32_t v : t) box.extend(positions[v]);
  return box;
}

double TriangleMesh::enclosedVolume() const {
  double sixTimes = 0;
  for (const auto& t : triangles)
    sixTimes += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
  return std::abs(sixTimes) / 6.0;
}

}  // namespace openfab::geometry
