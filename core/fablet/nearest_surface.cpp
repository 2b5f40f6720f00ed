#include "core/fablet/nearest_surface.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace openfab::fablet {
namespace {

// One Embree device for the process: creating one costs milliseconds and
// spawns Embree's thread pool, which scenes share.
RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (!d) throw std::runtime_error("Embree: cannot create a device");
    return d;
  }();
  return device;
}

struct QueryState {
  const std::vector<glm::vec3>* positions;
  const std::vector<std::array<std::uint32_t, 3>>* triangles;
  const std::vector<glm::vec4>* planes;
  glm::vec3 p;
  NearestPoint best;
};

bool visitTriangle(RTCPointQueryFunctionArguments* args) {
  auto* s = static_cast<QueryState*>(args->userPtr);
  const glm::vec4& plane = (*s->planes)[args->primID];
  if (std::abs(glm::dot(glm::vec3(plane), s->p) - plane.w) > s->best.distance) return false;
  const auto& t = (*s->triangles)[args->primID];
  const auto& pos = *s->positions;
  NearestPoint c = NearestSurface::closestOnTriangle(s->p, pos[t[0]], pos[t[1]], pos[t[2]]);
  // Ties go to the lower triangle index, so the answer does not depend on
  // the BVH's traversal order.
  if (c.distance < s->best.distance || (c.distance == s->best.distance && args->primID < s->best.triangle)) {
    c.triangle = args->primID;
    s->best = c;
    if (c.distance < args->query->radius) {
      args->query->radius = c.distance;
      return true;
    }
  }
  return false;
}

}  // namespace

struct NearestSurface::Scene {
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
  }
};

NearestSurface::NearestSurface(std::vector<glm::vec3> positions, std::vector<std::array<std::uint32_t, 3>> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)), scene_(std::make_unique<Scene>()) {
  planes_.reserve(triangles_.size());
  for (const auto& t : triangles_) {
    const glm::vec3 a = positions_[t[0]];
    const glm::vec3 n = glm::cross(positions_[t[1]] - a, positions_[t[2]] - a);
    const float length = glm::length(n);
    // A degenerate triangle has no plane: never reject it.
    planes_.push_back(length > 0 ? glm::vec4(n / length, glm::dot(n / length, a)) : glm::vec4(0.0f));
  }
  RTCDevice device = embreeDevice();
  scene_->scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree reads vertices with 16-byte loads: the buffer needs one float of
  // slack after the last vertex, which the shared buffer API lets us give.
  positions_.reserve(positions_.size() + 1);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions_.data(), 0,
                             sizeof(glm::vec3), positions_.size());
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                             sizeof(std::array<std::uint32_t, 3>), triangles_.size());
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_->scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_->scene);
}

NearestSurface::~NearestSurface() = default;

std::size_t NearestSurface::bytes() const {
  // Embree's BVH is about as large as the triangles it indexes.
  return positions_.capacity() * sizeof(glm::vec3) + 2 * triangles_.capacity() * sizeof(triangles_[0]) +
         planes_.capacity() * sizeof(glm::vec4);
}

NearestPoint NearestSurface::query(const glm::vec3& p, float radius) const {
  QueryState state{&positions_, &triangles_, &planes_, p, {}};
  RTCPointQuery q;
  q.x = p.x;
  q.y = p.y;
  q.z = p.z;
  q.time = 0.0f;
  q.radius = radius;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene_->scene, &q, &context, visitTriangle, &state);
  if (!std::isfinite(state.best.distance) && std::isfinite(radius)) return query(p);
  return state.best;
}

NearestPoint NearestSurface::closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                               const glm::vec3& c) {
  NearestPoint r;
  auto done = [&](glm::vec3 w) {
    r.weights = w;
    r.point = w.x * a + w.y * b + w.z * c;
    r.distance = glm::length(p - r.point);
    return r;
  };
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return done({1, 0, 0});
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return done({0, 1, 0});
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const float v = d1 / (d1 - d3);
    return done({1 - v, v, 0});
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return done({0, 0, 1});
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const float w = d2 / (d2 - d6);
    return done({1 - w, 0, w});
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return done({0, 1 - w, w});
  }
  const float denom = 1.0f / (va + vb + vc);
  const float v = vb * denom, w = vc * denom;
  return done({1 - v - w, v, w});
}

}  // namespace openfab::fablet
