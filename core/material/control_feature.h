#pragma once
// A control feature of the feature-based design tool (paper §3.2): a point,
// an axis (infinite line), a plane or a line segment, with the hard
// material inside the core radius and a transition over the boundary
// radius beyond it. g(u) of eq. 4 is influence().
#include <glm/vec3.hpp>

#include "core/material/transition.h"

namespace openfab::material {

struct ControlFeature {
  enum class Kind { Point, Axis, Plane, Segment };
  Kind kind = Kind::Point;
  // Point: the point. Axis: a point on it. Plane: a point on it.
  // Segment: the first end.
  glm::dvec3 origin{0};
  // Axis: direction. Plane: normal. Segment: the second end. Unused for a
  // point. Directions need not be unit length.
  glm::dvec3 vector{0, 0, 1};
  double coreRadius = 0;      // distance with share 1, mm
  double boundaryRadius = 0;  // width of the transition beyond the core, mm
  Transition transition = Transition::linear();

  // u of eq. 4: the minimum distance from p to the feature, mm.
  double distance(const glm::dvec3& p) const;
  // g(u): the hard-material share this feature asks for at p, in [0, 1].
  double influence(const glm::dvec3& p) const;
};

}  // namespace openfab::material
