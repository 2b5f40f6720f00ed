// The micropolygon pattern of one patch: it tiles the patch exactly (areas
// add up, no fold), it is a disk (every inner edge has two triangles), and
// each edge is cut into exactly its own segment count, so a neighbour with
// the same count meets it vertex for vertex.
#include <gtest/gtest.h>

#include <map>

#include "core/tessellate/micro_triangulation.h"

namespace openfab::tessellate {
namespace {

double signedArea(const MicroTriangulation& m, const std::array<std::uint32_t, 3>& t) {
  // In the (w1, w2) plane the patch has area 1/2.
  const glm::dvec3& a = m.vertices[t[0]].weights;
  const glm::dvec3& b = m.vertices[t[1]].weights;
  const glm::dvec3& c = m.vertices[t[2]].weights;
  return 0.5 * ((b[1] - a[1]) * (c[2] - a[2]) - (c[1] - a[1]) * (b[2] - a[2]));
}

TEST(MicroTriangulation, KeptPatternsAreWhatAFreshTriangulationGives) {
  // Counts come back after others, after more than kPatterns others (so
  // their slot was taken and rebuilt in place), and one pattern follows
  // another of a different size in a reused slot: each call must still
  // give the counts' own pattern.
  std::vector<std::array<std::uint32_t, 3>> sequence = {{3, 1, 2}, {7, 2, 5}, {7, 2, 5}, {7, 3, 5}, {7, 3, 4},
                                                        {1, 1, 1}, {7, 3, 4}, {5, 7, 2}};
  const std::uint32_t last = MicroPatterns::kPatterns + 2;
  for (std::uint32_t n = 1; n <= last; ++n) sequence.push_back({n, n + 1, 2});
  sequence.push_back({3, 1, 2});           // evicted long ago: rebuilt
  sequence.push_back({last, last + 1, 2});  // among the last ones: kept
  sequence.push_back({2, 3, 2});           // evicted since: rebuilt
  MicroPatterns patterns;
  for (const auto& segments : sequence) {
    SCOPED_TRACE(testing::Message() << segments[0] << "," << segments[1] << "," << segments[2]);
    MicroTriangulation fresh;
    triangulate(segments, fresh);
    const MicroTriangulation& kept = patterns.pattern(segments);
    EXPECT_EQ(kept.segments, segments);
    ASSERT_EQ(kept.vertices.size(), fresh.vertices.size());
    for (std::size_t i = 0; i < fresh.vertices.size(); ++i) {
      EXPECT_EQ(kept.vertices[i].kind, fresh.vertices[i].kind);
      EXPECT_EQ(kept.vertices[i].index, fresh.vertices[i].index);
      EXPECT_EQ(kept.vertices[i].step, fresh.vertices[i].step);
      EXPECT_EQ(kept.vertices[i].weights, fresh.vertices[i].weights);
    }
    EXPECT_EQ(kept.triangles, fresh.triangles);
  }
  // Found: the second {7, 2, 5} and {7, 3, 4}, and the last of the run.
  EXPECT_EQ(patterns.built(), sequence.size() - 3);
}

TEST(MicroTriangulation, PatternsKeepTheLastOnesAskedForAndNoMore) {
  MicroPatterns patterns;
  patterns.pattern({4, 4, 4});
  patterns.pattern({4, 4, 4});
  EXPECT_EQ(patterns.built(), 1u);
  // kPatterns - 1 others fill the cache; {4, 4, 4}, asked for again, stays
  // when one more evicts the least recently used of them, {1, 2, 1}.
  for (std::uint32_t n = 1; n < MicroPatterns::kPatterns; ++n) patterns.pattern({n, 2, 1});
  EXPECT_EQ(patterns.built(), MicroPatterns::kPatterns);
  patterns.pattern({4, 4, 4});
  patterns.pattern({40, 2, 1});
  EXPECT_EQ(patterns.built(), MicroPatterns::kPatterns + 1);
  patterns.pattern({4, 4, 4});
  patterns.pattern({2, 2, 1});
  EXPECT_EQ(patterns.built(), MicroPatterns::kPatterns + 1);
  patterns.pattern({1, 2, 1});
  EXPECT_EQ(patterns.built(), MicroPatterns::kPatterns + 2);
}

TEST(MicroTriangulation, TilesThePatchAndCutsEachEdgeIntoItsOwnCount) {
  const std::array<std::uint32_t, 3> cases[] = {{1, 1, 1}, {2, 1, 1}, {2, 2, 2}, {3, 1, 2}, {3, 3, 3},
                                                {7, 2, 5}, {1, 9, 1}, {16, 16, 16}, {31, 4, 29}};
  MicroTriangulation m;
  for (const auto& segments : cases) {
    SCOPED_TRACE(testing::Message() << segments[0] << "," << segments[1] << "," << segments[2]);
    triangulate(segments, m);
    double area = 0;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& t : m.triangles) {
      const double a = signedArea(m, t);
      EXPECT_GT(a, 0.0);  // same winding as the patch, nothing folded
      area += a;
      for (int k = 0; k < 3; ++k) ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    }
    EXPECT_NEAR(area, 0.5, 1e-12);
    int boundary = 0;
    for (const auto& [e, count] : edges) {
      ASSERT_LE(count, 2);
      if (count == 1) {
        ++boundary;
        // A boundary edge lies on a patch edge: one weight is zero at both ends.
        const glm::dvec3& a = m.vertices[e.first].weights;
        const glm::dvec3& b = m.vertices[e.second].weights;
        EXPECT_TRUE((a[0] == 0 && b[0] == 0) || (a[1] == 0 && b[1] == 0) || (a[2] == 0 && b[2] == 0));
      }
    }
    EXPECT_EQ(boundary, int(segments[0] + segments[1] + segments[2]));
    // Edge points sit at step / segments along their edge.
    for (const MicroVertex& v : m.vertices) {
      if (v.kind == MicroVertex::Kind::Edge) {
        EXPECT_EQ(v.weights[(v.index + 1) % 3], double(v.step) / segments[v.index]);
      }
    }
  }
}

TEST(MicroTriangulation, SegmentsKeepPiecesNoLongerThanTheTarget) {
  EXPECT_EQ(segmentsFor(1.0, 1.0), 1u);
  EXPECT_EQ(segmentsFor(1.0001, 1.0), 2u);
  EXPECT_EQ(segmentsFor(10.0, 0.3), 34u);
  EXPECT_EQ(segmentsFor(0.0, 0.3), 1u);
  EXPECT_THROW(segmentsFor(1e9, 1e-3), std::length_error);
}

}  // namespace
}  // namespace openfab::tessellate
