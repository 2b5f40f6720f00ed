#include "core/gpu/reference/feature_field.h"

#include <cmath>

namespace openfab::gpu::reference {
namespace {
// The paper leaves the exponential's rate open; 4 gives its Figure 4's
// fast-then-slow fall and must equal OFLP_EXPONENTIAL_RATE in the GLSL.
constexpr float kExponentialRate = 4.0f;
}  // namespace

float distanceToPoint(glm::vec3 p, glm::vec3 point) { return glm::length(p - point); }

float distanceToAxis(glm::vec3 p, glm::vec3 origin, glm::vec3 direction) {
  glm::vec3 u = glm::normalize(direction);
  glm::vec3 d = p - origin;
  return glm::length(d - glm::dot(d, u) * u);
}

float distanceToPlane(glm::vec3 p, glm::vec3 origin, glm::vec3 normal) {
  return std::abs(glm::dot(p - origin, glm::normalize(normal)));
}

float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  glm::vec3 ab = b - a;
  float len2 = glm::dot(ab, ab);
  float t = len2 > 0.0f ? glm::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

float featureTransition(float d, float coreRadius, float boundaryRadius, Transition transition) {
  if (d <= coreRadius) return 1.0f;
  if (d >= coreRadius + boundaryRadius) return 0.0f;
  float t = (d - coreRadius) / boundaryRadius;
  switch (transition) {
    case Transition::Exponential: {
      float end = std::exp(-kExponentialRate);
      return (std::exp(-kExponentialRate * t) - end) / (1.0f - end);
    }
    case Transition::Smoothstep:
      return 1.0f - t * t * (3.0f - 2.0f * t);
    case Transition::Linear:
      break;
  }
  return 1.0f - t;
}

float featureDistance(const Feature& f, glm::vec3 p) {
  switch (f.kind) {
    case FeatureKind::Axis: return distanceToAxis(p, f.a, f.b);
    case FeatureKind::Plane: return distanceToPlane(p, f.a, f.b);
    case FeatureKind::Segment: return distanceToSegment(p, f.a, f.b);
    case FeatureKind::Point: break;
  }
  return distanceToPoint(p, f.a);
}

float featureInfluence(const Feature& f, glm::vec3 p) {
  return featureTransition(featureDistance(f, p), f.coreRadius, f.boundaryRadius, f.transition);
}

float featureComposition(std::span<const Feature> features, glm::vec3 p) {
  float sum = 0.0f;
  for (const Feature& f : features) sum += featureInfluence(f, p);
  return glm::clamp(sum, 0.0f, 1.0f);
}

}  // namespace openfab::gpu::reference
