#pragma once
// One patch of a displaced surface as nearest-point queries search it: its
// displaced micro triangles in a small bounding volume hierarchy, and each
// micro vertex's barycentric weights in the patch's base triangle, so a hit
// can be named as a point of the base surface (whose attributes the volume
// phase's @nearest varyings read).
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/fablet/nearest_surface.h"

namespace openfab::fablet {

// The best micro triangle found so far for one query point. Equal
// distances go to the lower (patch, micro) pair.
struct MicroHit {
  float distance = std::numeric_limits<float>::infinity();
  std::uint32_t patch = ~0u;
  std::uint32_t micro = 0;
  glm::vec3 point{0.0f};
  glm::vec3 weights{1.0f, 0.0f, 0.0f};  // of the micro triangle's corners

  bool improvedBy(float d, std::uint32_t p, std::uint32_t m) const {
    return d < distance || (d == distance && (p < patch || (p == patch && m < micro)));
  }
};

class PatchGeometry {
 public:
  // `flat`: the patch's corners on the base surface; `base` and
  // `positions`: each micro vertex before and after displacement (mm);
  // `weights`: each vertex in the base triangle `triangle`; `triangles`:
  // index triples.
  PatchGeometry(std::uint32_t triangle, const std::array<glm::vec3, 3>& flat, const std::vector<glm::vec3>& base,
                std::vector<glm::vec3> positions, std::vector<glm::vec3> weights,
                const std::vector<std::array<std::uint32_t, 3>>& triangles);

  // A lower bound of the distance from p to the patch's micro triangles,
  // 1-Lipschitz in p: the distance to its box or, where larger, to its
  // prism (see Prism). Where the box alone is farther than `beyond`, the
  // box's distance: a caller that drops what lies beyond needs no more,
  // and the prism costs a closest point on a triangle.
  float lowerBound(const glm::vec3& p, float beyond = std::numeric_limits<float>::infinity()) const;

  // Improves `best` with this patch's (number `patch`) micro triangles
  // nearer to p than best.distance, skipping what cannot improve it by
  // more than `tolerance` (mm): afterwards best.distance is within the
  // tolerance of the nearest of them (and of the best before). Or, once
  // best.distance is below `enough`, stops there: a step result needs no
  // nearer point (Exactness::enough).
  void search(const glm::vec3& p, std::uint32_t patch, float tolerance, MicroHit& best, float enough = 0) const;

  // Tests one micro triangle, unless its plane is farther than `limit`.
  void test(const glm::vec3& p, std::uint32_t patch, std::uint32_t micro, MicroHit& best,
            float limit = std::numeric_limits<float>::infinity()) const;

  // The hit as a point of the base surface: its base triangle and weights.
  NearestPoint resolve(const MicroHit& hit) const;

  std::size_t bytes() const;

 private:
  struct Node {
    glm::vec3 lo;
    std::uint32_t first;  // leaf: first triangle; inner: first child (the second follows)
    glm::vec3 hi;
    std::uint32_t count;  // triangles in a leaf, 0 for an inner node
  };
  struct Corners {
    glm::vec3 a, b, c;
  };
  // The flat patch grown in its plane by the longest tangential
  // displacement, between the lowest and the highest displaced height
  // above the plane. Every micro vertex lies in it, and it is convex, so it
  // holds every micro triangle. Unlike the box it follows the patch's
  // tilt: from a point above or below a patch it bounds the distance to
  // within the relief's height, which is what lets a query deep inside a
  // rounded part skip most of the surface.
  struct Prism {
    Corners flat;
    glm::vec3 normal{0.0f};  // zero when the patch is degenerate
    float offset = 0, lo = 0, hi = 0, grow = 0;
  };
  float prismDistance(const glm::vec3& p) const;
  // test(), inlined into search()'s leaves, which call it for every micro
  // triangle they reach (out of line the call was a tenth of the test).
  [[gnu::always_inline]] inline void testInline(const glm::vec3& p, std::uint32_t patch, std::uint32_t micro,
                                                MicroHit& best, float limit) const;
  Corners corners(std::uint32_t micro) const {
    const auto& t = triangles_[micro];
    return {positions_[t[0]], positions_[t[1]], positions_[t[2]]};
  }
  // The tree is built over positions in the Morton order of the triangles'
  // centroids: `order` names the triangle at each position, `codes` holds
  // its code (ascending). One sort replaces a selection at every level
  // (the median split's build was 7 % of the 3-inch Spikes).
  struct MortonOrder {
    std::vector<std::uint32_t> codes, order;
  };
  static MortonOrder mortonOrder(const std::vector<glm::vec3>& centroids);
  void build(std::uint32_t node, std::uint32_t first, std::uint32_t count, const MortonOrder& morton);
  static float boxDistanceSquared(const glm::vec3& p, const glm::vec3& lo, const glm::vec3& hi) {
    const glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
    return glm::dot(d, d);
  }

  // A cache entry is a few tens of bytes per micro triangle: vertices and
  // their weights once, 16-bit corner indices (a patch has at most a few
  // thousand vertices), and a plane per triangle (unit normal, offset;
  // zero when degenerate), which rejects most triangles of a leaf with one
  // dot product before their corners are read.
  std::uint32_t triangle_;
  std::vector<glm::vec3> positions_;                      // per micro vertex
  std::vector<glm::vec3> weights_;                        // per micro vertex
  std::vector<std::array<std::uint16_t, 3>> triangles_;   // in leaf order
  std::vector<glm::vec4> planes_;                         // of triangles_
  std::vector<Node> nodes_;
  Prism prism_;
};

}  // namespace openfab::fablet
