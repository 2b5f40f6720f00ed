// One displaced patch's micro triangles in their BVH (Morton order, split
// where the codes' highest bit differs): a search finds the nearest micro
// triangle within its tolerance, checked against brute force, on a bumpy
// patch and on triangles whose centroids coincide (equal codes); given a
// first step, it stops at a point nearer than that.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "core/fablet/patch_geometry.h"

namespace openfab::fablet {
namespace {

struct Micro {
  std::array<glm::vec3, 3> flat;
  std::vector<glm::vec3> base, positions, weights;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The flat triangle a, b, c cut into n^2 micro triangles and displaced by
// `bump` (a function of the flat point).
template <typename Bump>
Micro gridPatch(const std::array<glm::vec3, 3>& flat, int n, Bump bump) {
  Micro m;
  m.flat = flat;
  std::vector<std::vector<std::uint32_t>> index(n + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n - i; ++j) {
      const glm::vec3 w(float(n - i - j) / n, float(i) / n, float(j) / n);
      const glm::vec3 p = w.x * flat[0] + w.y * flat[1] + w.z * flat[2];
      index[i].push_back(static_cast<std::uint32_t>(m.base.size()));
      m.base.push_back(p);
      m.positions.push_back(p + bump(p));
      m.weights.push_back(w);
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n - i; ++j) {
      m.triangles.push_back({index[i][j], index[i + 1][j], index[i][j + 1]});
      if (j + 1 < n - i) m.triangles.push_back({index[i + 1][j], index[i + 1][j + 1], index[i][j + 1]});
    }
  return m;
}

float bruteForce(const Micro& m, const glm::vec3& p) {
  float best = std::numeric_limits<float>::infinity();
  for (const auto& t : m.triangles)
    best = std::min(best,
                    NearestSurface::closestOnTriangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]).distance);
  return best;
}

// Searches from random points around the patch, each from scratch, and
// compares with brute force: never nearer than the truth, never farther
// than the tolerance above it, and the hit is the distance it reports.
void expectSearchesMatchBruteForce(const Micro& m, float tolerance, std::uint32_t seed) {
  const PatchGeometry geometry(7, m.flat, m.base, m.positions, m.weights, m.triangles);
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-lo);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 margin = 0.3f * (hi - lo) + 0.5f;
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int q = 0; q < 400; ++q) {
    const glm::vec3 p = lo - margin + glm::vec3(unit(random), unit(random), unit(random)) * (hi - lo + 2.0f * margin);
    MicroHit best;
    geometry.search(p, 3, tolerance, best);
    const float truth = bruteForce(m, p);
    ASSERT_EQ(best.patch, 3u);
    EXPECT_GE(best.distance, truth * (1 - 1e-5f) - 1e-6f) << "query " << q;
    EXPECT_LE(best.distance, truth + tolerance + 1e-5f) << "query " << q;
    EXPECT_NEAR(glm::length(best.point - p), best.distance, 1e-4f) << "query " << q;
    // The lower bound never exceeds the distance found; beyond a distance
    // the caller names, it may be the box's alone, which is no larger.
    EXPECT_LE(geometry.lowerBound(p), best.distance + 1e-5f) << "query " << q;
    EXPECT_LE(geometry.lowerBound(p, 0.0f), geometry.lowerBound(p)) << "query " << q;
    EXPECT_EQ(geometry.lowerBound(p, 1e9f), geometry.lowerBound(p)) << "query " << q;
  }
}

TEST(PatchGeometry, SearchMatchesBruteForceOnABumpyPatch) {
  const Micro m = gridPatch({glm::vec3(0, 0, 0), glm::vec3(10, 0, 1), glm::vec3(0, 9, -2)}, 24, [](glm::vec3 p) {
    return glm::vec3(0.05f * std::sin(2 * p.y), 0.0f, 0.6f * std::sin(1.7f * p.x) * std::cos(1.3f * p.y));
  });
  expectSearchesMatchBruteForce(m, 0.0f, 1);
  expectSearchesMatchBruteForce(m, 0.05f, 2);
}

TEST(PatchGeometry, AFlatPatchAlongTheAxesIsSearchedWhole) {
  // Every centroid at z = 0: the codes' z bits are all zero.
  const Micro m = gridPatch({glm::vec3(0, 0, 0), glm::vec3(4, 0, 0), glm::vec3(0, 4, 0)}, 16,
                            [](glm::vec3) { return glm::vec3(0.0f); });
  expectSearchesMatchBruteForce(m, 0.0f, 3);
}

TEST(PatchGeometry, TrianglesWithOneCentroidSplitInTheMiddle) {
  // Triangles rotated about one axis, at five heights: their centroids
  // lie on the axis, so groups of them share a Morton code and split by
  // count alone. (The flat triangle holds the unit disc the corners lie
  // over, as a patch's flat triangle holds its micro vertices.)
  Micro m;
  m.flat = {glm::vec3(0, 2.1f, 0), glm::vec3(-1.9f, -1.1f, 0), glm::vec3(1.9f, -1.1f, 0)};
  for (int k = 0; k < 37; ++k) {
    const float a = 0.17f * float(k);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (int c = 0; c < 3; ++c) {
      const float t = a + 2.0943951f * float(c);
      const glm::vec3 p(std::cos(t), std::sin(t), 0.02f * float(k % 5) - 0.04f * float(c == 1) + 0.04f * float(c == 2));
      m.positions.push_back(p);
      m.base.push_back(glm::vec3(p.x, p.y, 0.0f));
      m.weights.push_back(glm::vec3(c == 0, c == 1, c == 2));
    }
    m.triangles.push_back({base, base + 1, base + 2});
  }
  expectSearchesMatchBruteForce(m, 0.0f, 4);
}

TEST(PatchGeometry, ASearchGivenEnoughStopsAtAPointNearerThanIt) {
  // A step result (Exactness::enough) needs only some point nearer than
  // its first step: below it the search stops at the first it finds, a
  // real point of the patch; above it the search is as exact as ever.
  const Micro m = gridPatch({glm::vec3(0, 0, 0), glm::vec3(10, 0, 1), glm::vec3(0, 9, -2)}, 24, [](glm::vec3 p) {
    return glm::vec3(0.0f, 0.0f, 0.6f * std::sin(1.7f * p.x) * std::cos(1.3f * p.y));
  });
  const PatchGeometry geometry(7, m.flat, m.base, m.positions, m.weights, m.triangles);
  constexpr float kEnough = 1.5f;
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  int below = 0, stoppedEarly = 0, above = 0;
  for (int q = 0; q < 400; ++q) {
    const glm::vec3 p(-2.0f + 14.0f * unit(random), -2.0f + 13.0f * unit(random), -4.0f + 8.0f * unit(random));
    MicroHit best;
    geometry.search(p, 3, 0.0f, best, kEnough);
    const float truth = bruteForce(m, p);
    ASSERT_EQ(best.patch, 3u);
    EXPECT_NEAR(glm::length(best.point - p), best.distance, 1e-4f) << "query " << q;
    EXPECT_GE(best.distance, truth * (1 - 1e-5f) - 1e-6f) << "query " << q;
    if (truth < kEnough) {
      ++below;
      EXPECT_LT(best.distance, kEnough) << "query " << q;
      stoppedEarly += best.distance > truth + 1e-3f;
    } else {
      ++above;
      EXPECT_LE(best.distance, truth + 1e-5f) << "query " << q;
    }
  }
  EXPECT_GT(below, 50);
  EXPECT_GT(above, 50);
  EXPECT_GT(stoppedEarly, 10);  // it did not search on for the nearest
}

}  // namespace
}  // namespace openfab::fablet
