#pragma once
// Nearest-surface queries for the volume phase (thesis §4.5, §6.1 "Nearest
// query acceleration"): for a voxel centre, the closest point of the
// object's surface, its triangle and barycentric coordinates.
//
// Queries go through an Embree BVH (rtcPointQuery) with a search radius
// the caller bounds. An unbounded query costs about 8 us; but distance is
// 1-Lipschitz, |d(p) - d(q)| <= |p - q|, so the distance of the previous
// voxel of a run plus the step between them bounds the next query, and a
// bounded query visits only the few BVH nodes near the answer. VoxelSpan
// runs make that chaining natural (fablet_volume_stage.cpp).
//
// Until the geometry stages land (micropolygons, displacement), the surface
// is the object's undisplaced mesh in printer millimetres.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace openfab::fablet {

struct NearestPoint {
  glm::vec3 point{0.0f};
  float distance = std::numeric_limits<float>::infinity();  // unsigned
  std::uint32_t triangle = 0;
  glm::vec3 weights{1.0f, 0.0f, 0.0f};  // barycentric weights of the triangle's corners
};

class NearestSurface {
 public:
  NearestSurface(std::vector<glm::vec3> positions, std::vector<std::array<std::uint32_t, 3>> triangles);
  ~NearestSurface();
  NearestSurface(const NearestSurface&) = delete;
  NearestSurface& operator=(const NearestSurface&) = delete;

  // The nearest surface point to `p`, searched within `radius` (infinity
  // when nothing is known). A radius below the true distance, which float
  // rounding of a Lipschitz bound can give, costs a second, unbounded
  // query. Thread-safe.
  NearestPoint query(const glm::vec3& p, float radius = std::numeric_limits<float>::infinity()) const;
  // The nearest surface point within `radius` of `p`; distance infinity
  // when there is none. Thread-safe.
  NearestPoint queryWithin(const glm::vec3& p, float radius) const;

  // A triangle, its distance to some reference point c (a cell centre),
  // and the direction u from its closest point to c, in 1/127 steps (zero
  // when c lies on it). Distance to a triangle is a convex function whose
  // gradient at c is u, so d(p) >= distance + u . (p - c) for every p: a
  // bound that sees on which side of c a candidate lies, where
  // distance - |p - c| does not.
  struct Candidate {
    float distance;
    std::uint32_t triangle;
    std::array<std::int8_t, 4> direction{};  // x, y, z, unused
    // Nearest first; ties by index, so lists never depend on BVH order.
    bool operator<(const Candidate& o) const {
      return distance < o.distance || (distance == o.distance && triangle < o.triangle);
    }
  };
  // Every triangle within `radius` of `c`, nearest first (ties by index).
  std::vector<Candidate> collect(const glm::vec3& c, float radius) const;
  // Triangle t as a candidate relative to c.
  Candidate candidate(const glm::vec3& c, std::uint32_t t) const;
  // The nearest point to `p` among `candidates` (sorted as collect() gives
  // them, relative to `centre`). The scan stops at the first candidate
  // whose lower bound distance - |p - centre| exceeds the best found, and
  // skips those whose convexity bound (see Candidate) does, so only a few
  // get the full closest-point test. Only points within `radius` count:
  // with none, the result's distance is `radius`. The scan stops at the
  // first point nearer than `enough`, which then is the answer.
  NearestPoint nearestAmong(const glm::vec3& p, std::span<const Candidate> candidates, const glm::vec3& centre,
                            float radius = std::numeric_limits<float>::infinity(), float enough = 0) const;

  std::size_t bytes() const;

  // The closest point of triangle (a, b, c) to p, with its barycentric
  // weights (Ericson, Real-Time Collision Detection §5.1.5).
  static NearestPoint closestOnTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

 private:
  // Tests triangle t against the best so far (plane rejection first).
  void consider(const glm::vec3& p, std::uint32_t t, NearestPoint& best) const;

  struct Scene;
  std::vector<glm::vec3> positions_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  // What a query reads of one triangle, in one cache line: its corners
  // and the unit normal and offset of its plane. A triangle whose plane is
  // farther than the best point so far cannot hold a nearer one, which
  // rejects many candidates before the full closest-point test; keeping
  // the corners beside the plane saves three scattered vertex reads per
  // test (queries visit candidates in distance order, not memory order).
  struct alignas(64) Corners {
    glm::vec4 plane;
    glm::vec3 a, b, c;
  };
  std::vector<Corners> corners_;
  std::unique_ptr<Scene> scene_;
};

}  // namespace openfab::fablet
