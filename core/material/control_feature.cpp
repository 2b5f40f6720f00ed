#include "core/material/control_feature.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace openfab::material {

double ControlFeature::distance(const glm::dvec3& p) const {
  const glm::dvec3 d = p - origin;
  switch (kind) {
    case Kind::Point:
      return glm::length(d);
    case Kind::Axis: {
      const glm::dvec3 axis = glm::normalize(vector);
      return glm::length(d - glm::dot(d, axis) * axis);
    }
    case Kind::Plane:
      return std::abs(glm::dot(d, glm::normalize(vector)));
    case Kind::Segment: {
      const glm::dvec3 s = vector - origin;
      const double len2 = glm::dot(s, s);
      const double t = len2 > 0 ? std::clamp(glm::dot(d, s) / len2, 0.0, 1.0) : 0.0;
      return glm::length(d - t * s);
    }
  }
  return 0;
}

double ControlFeature::influence(const glm::dvec3& p) const {
  const double u = distance(p);
  if (u <= coreRadius) return 1;
  if (boundaryRadius <= 0 || u >= coreRadius + boundaryRadius) return 0;
  return transition((u - coreRadius) / boundaryRadius);
}

}  // namespace openfab::material
