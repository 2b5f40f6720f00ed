#pragma once
// Feature fields of the digital-material-design paper (§3, eq. 3-4), the C++
// twin of shaders/openfl/feature_field.glsl. A control feature attracts
// material 1 (the hard material): its influence g(d) is 1 within the core
// radius, falls to 0 across the boundary band by a transition function,
// and the influences of all features add up, clamped to [0, 1] (h in eq. 4).
// Reusable on the CPU, e.g. by dithering to build continuous material fields.
#include <span>

#include <glm/glm.hpp>

namespace openfab::gpu::reference {

// Values match the GLSL OFL_FEATURE_* / OFL_TRANSITION_* constants.
enum class FeatureKind : int { Point = 0, Axis = 1, Plane = 2, Segment = 3 };
enum class Transition : int { Linear = 0, Exponential = 1, Smoothstep = 2 };

struct Feature {
  FeatureKind kind = FeatureKind::Point;
  glm::vec3 a{0.0f};  // point; a point on the axis / plane; segment start
  glm::vec3 b{0.0f};  // axis direction / plane normal (any length); segment end
  float coreRadius = 0.0f;
  float boundaryRadius = 0.0f;
  Transition transition = Transition::Linear;
};

float distanceToPoint(glm::vec3 p, glm::vec3 point);
float distanceToAxis(glm::vec3 p, glm::vec3 origin, glm::vec3 direction);
float distanceToPlane(glm::vec3 p, glm::vec3 origin, glm::vec3 normal);  // unsigned
float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b);

// g(d): 1 for d <= core, 0 for d >= core + boundary, the transition between.
float featureTransition(float d, float coreRadius, float boundaryRadius, Transition transition);
float featureDistance(const Feature& f, glm::vec3 p);
float featureInfluence(const Feature& f, glm::vec3 p);
// Fraction of material 1 at p: h(sum of influences), in [0, 1].
float featureComposition(std::span<const Feature> features, glm::vec3 p);

}  // namespace openfab::gpu::reference
