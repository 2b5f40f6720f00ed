#include "core/fablet/nearest_surface.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace openfab::fablet {
namespace {

// One Embree device for the process: creating one costs milliseconds.
// No "threads=" setting: Embree built on TBB turns it into a process-wide
// tbb::global_control, which would cap every parallel loop of the engine
// at that many threads (measured: "threads=1" left renders on one core).
RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree: cannot create a device");
    return d;
  }();
  return device;
}

struct QueryState {
  const NearestSurface* surface;
  glm::vec3 p;
  NearestPoint best;
};

struct CollectState {
  const NearestSurface* surface;
  glm::vec3 c;
  float radius;
  std::vector<NearestSurface::Candidate>* out;
};

// Rounding a unit vector's components to 1/127 moves it by at most
// sqrt(3) / 254 < 0.007; bounds subtract this much of |p - c|.
constexpr float kDirectionError = 0.007f;

// One Embree point query around p; `visit` sees every triangle whose
// bounds meet the sphere.
void pointQuery(RTCScene scene, const glm::vec3& p, float radius, RTCPointQueryFunction visit, void* state) {
  RTCPointQuery q;
  q.x = p.x;
  q.y = p.y;
  q.z = p.z;
  q.time = 0.0f;
  q.radius = radius;
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene, &q, &context, visit, state);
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
  corners_.reserve(triangles_.size());
  for (const auto& t : triangles_) {
    const glm::vec3 a = positions_[t[0]], b = positions_[t[1]], c = positions_[t[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    // A degenerate triangle has no plane: never reject it.
    corners_.push_back({length > 0 ? glm::vec4(n / length, glm::dot(n / length, a)) : glm::vec4(0.0f), a, b, c});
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

void NearestSurface::consider(const glm::vec3& p, std::uint32_t t, NearestPoint& best) const {
  const Corners& k = corners_[t];
  if (std::abs(glm::dot(glm::vec3(k.plane), p) - k.plane.w) > best.distance) return;
  NearestPoint c = closestOnTriangle(p, k.a, k.b, k.c);
  // Ties go to the lower triangle index, so the answer does not depend on
  // the order candidates are visited in.
  if (c.distance < best.distance || (c.distance == best.distance && t < best.triangle)) {
    c.triangle = t;
    best = c;
  }
}

std::size_t NearestSurface::bytes() const {
  // Embree's BVH is about as large as the triangles it indexes.
  return positions_.capacity() * sizeof(glm::vec3) + 2 * triangles_.capacity() * sizeof(triangles_[0]) +
         corners_.capacity() * sizeof(Corners);
}

NearestPoint NearestSurface::query(const glm::vec3& p, float radius) const {
  const NearestPoint near = queryWithin(p, radius);
  if (!std::isfinite(near.distance) && std::isfinite(radius)) return query(p);
  return near;
}

NearestPoint NearestSurface::queryWithin(const glm::vec3& p, float radius) const {
  // Starting from `radius` keeps triangles whose boxes meet the sphere but
  // that lie farther out.
  QueryState state{this, p, {}};
  state.best.distance = radius;
  pointQuery(scene_->scene, p, radius, [](RTCPointQueryFunctionArguments* args) {
    auto* s = static_cast<QueryState*>(args->userPtr);
    s->surface->consider(s->p, args->primID, s->best);
    if (s->best.distance < args->query->radius) {
      args->query->radius = s->best.distance;
      return true;
    }
    return false;
  }, &state);
  return state.best.distance < radius ? state.best : NearestPoint{};
}

std::vector<NearestSurface::Candidate> NearestSurface::collect(const glm::vec3& c, float radius) const {
  std::vector<Candidate> out;
  CollectState state{this, c, radius, &out};
  pointQuery(scene_->scene, c, radius, [](RTCPointQueryFunctionArguments* args) {
    auto* s = static_cast<CollectState*>(args->userPtr);
    const Candidate k = s->surface->candidate(s->c, args->primID);
    if (k.distance <= s->radius) s->out->push_back(k);
    return false;
  }, &state);
  std::sort(out.begin(), out.end());
  return out;
}

NearestSurface::Candidate NearestSurface::candidate(const glm::vec3& c, std::uint32_t t) const {
  const Corners& k = corners_[t];
  const NearestPoint q = closestOnTriangle(c, k.a, k.b, k.c);
  Candidate out{q.distance, t, {}};
  if (q.distance > 0) {
    const glm::vec3 u = (c - q.point) / q.distance;
    for (int a = 0; a < 3; ++a) out.direction[a] = static_cast<std::int8_t>(std::lround(std::clamp(u[a], -1.0f, 1.0f) * 127));
  }
  return out;
}

NearestPoint NearestSurface::nearestAmong(const glm::vec3& p, std::span<const Candidate> candidates,
                                          const glm::vec3& centre, float radius, float enough) const {
  const glm::vec3 offset = p - centre;
  const float length = glm::length(offset);
  const glm::vec3 scaled = offset * (1.0f / 127);
  NearestPoint best;
  best.distance = radius;
  for (const Candidate& k : candidates) {
    // The margins keep float rounding from skipping an exact tie.
    const float margin = 1e-5f * (1.0f + k.distance);
    // |p - T| >= |c - T| - |p - c|: no later candidate can beat the best.
    if (k.distance - length - margin > best.distance) break;
    // Convexity: |p - T| >= |c - T| + u . (p - c), u known to 1/127.
    // (A zero direction, the point at c itself, knows nothing: the plain
    // triangle inequality. Tested as one word: std::array's == is a
    // memcmp call, 10 % of a displaced render.)
    const bool unknown = std::bit_cast<std::uint32_t>(k.direction) == 0;
    const float bound = k.distance + scaled.x * k.direction[0] + scaled.y * k.direction[1] +
                        scaled.z * k.direction[2] - (unknown ? length : kDirectionError * length);
    if (bound - margin > best.distance) continue;
    consider(p, k.triangle, best);
    if (best.distance < enough) break;
  }
  return best;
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
