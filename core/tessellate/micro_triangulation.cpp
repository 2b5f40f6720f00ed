#include "core/tessellate/micro_triangulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace openfab::tessellate {
namespace {

// One ordered row of points the strips stitch together, each with its
// position along the edge the row follows (0 at the edge's first corner).
struct Row {
  std::vector<std::uint32_t> points;
  std::vector<double> along;
};

// Triangulates the strip between an edge's points and the inner row that
// follows it, advancing along whichever row's next point comes first: the
// zipper keeps strip triangles no wider than the rows' own spacing.
void zip(const Row& outer, const Row& inner, std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::size_t a = 0, b = 0;
  const std::size_t aEnd = outer.points.size() - 1, bEnd = inner.points.size() - 1;
  while (a < aEnd || b < bEnd) {
    const bool advanceOuter = b == bEnd || (a < aEnd && outer.along[a + 1] <= inner.along[b + 1]);
    if (advanceOuter) {
      triangles.push_back({outer.points[a], outer.points[a + 1], inner.points[b]});
      ++a;
    } else {
      triangles.push_back({outer.points[a], inner.points[b + 1], inner.points[b]});
      ++b;
    }
  }
}

}  // namespace

std::uint32_t segmentsFor(double length, double target) {
  if (!(length > 0)) return 1;
  const double n = std::ceil(length / target);
  if (!(n < 1e6)) throw std::length_error("tessellation: an edge needs more than a million micropolygons");
  return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(n));
}

void triangulate(const std::array<std::uint32_t, 3>& segments, MicroTriangulation& out) {
  out.segments = {};  // until it is whole
  out.vertices.clear();
  out.triangles.clear();
  for (std::uint8_t c = 0; c < 3; ++c) {
    MicroVertex v;
    v.kind = MicroVertex::Kind::Corner;
    v.index = c;
    v.weights[c] = 1.0;
    out.vertices.push_back(v);
  }
  if (segments[0] == 1 && segments[1] == 1 && segments[2] == 1) {
    out.triangles.push_back({0, 1, 2});
    out.segments = segments;
    return;
  }

  // The edges' own points, corner to corner.
  std::array<Row, 3> edges;
  for (std::uint8_t e = 0; e < 3; ++e) {
    const std::uint8_t c0 = e, c1 = (e + 1) % 3;
    const std::uint32_t n = segments[e];
    edges[e].points.push_back(c0);
    edges[e].along.push_back(0.0);
    for (std::uint32_t i = 1; i < n; ++i) {
      MicroVertex v;
      v.kind = MicroVertex::Kind::Edge;
      v.index = e;
      v.step = i;
      const double t = double(i) / n;
      v.weights[c0] = 1.0 - t;
      v.weights[c1] = t;
      edges[e].points.push_back(static_cast<std::uint32_t>(out.vertices.size()));
      edges[e].along.push_back(t);
      out.vertices.push_back(v);
    }
    edges[e].points.push_back(c1);
    edges[e].along.push_back(1.0);
  }

  const std::uint32_t N = *std::max_element(segments.begin(), segments.end());
  std::array<Row, 3> inner;
  if (N <= 2) {
    // Too coarse for an inner grid: every edge fans to the centroid.
    MicroVertex centre;
    centre.weights = glm::dvec3(1.0 / 3.0);
    const auto id = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.push_back(centre);
    for (auto& row : inner) row = {{id}, {0.5}};
  } else {
    // Grid points (j, k) with weights ((N - j - k), j, k) / N, all three
    // at least 1: the grid without its outer row, which the strips replace.
    std::vector<std::uint32_t> id(std::size_t(N + 1) * (N + 1), 0);
    auto at = [&](std::uint32_t j, std::uint32_t k) -> std::uint32_t& { return id[std::size_t(j) * (N + 1) + k]; };
    for (std::uint32_t j = 1; j + 1 < N; ++j)
      for (std::uint32_t k = 1; j + k + 1 <= N; ++k) {
        MicroVertex v;
        v.weights = glm::dvec3(double(N - j - k) / N, double(j) / N, double(k) / N);
        at(j, k) = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(v);
      }
    for (std::uint32_t j = 1; j + 1 < N; ++j)
      for (std::uint32_t k = 1; j + k + 1 <= N; ++k) {
        if (j + k + 2 <= N) out.triangles.push_back({at(j, k), at(j + 1, k), at(j, k + 1)});
        if (j + k + 3 <= N) out.triangles.push_back({at(j + 1, k), at(j + 1, k + 1), at(j, k + 1)});
      }
    // The inner row along each edge, in the edge's direction; `along` is
    // the share of the edge's far corner among its two corners' weights.
    for (std::uint32_t s = 1; s + 1 < N; ++s) {
      const std::uint32_t j0 = s, k0 = 1;          // along edge 0 (k = 0)
      const std::uint32_t j1 = N - 1 - s, k1 = s;  // along edge 1 (i = 0)
      const std::uint32_t j2 = 1, k2 = N - 1 - s;  // along edge 2 (j = 0)
      inner[0].points.push_back(at(j0, k0));
      inner[0].along.push_back(double(j0) / double(N - k0));
      inner[1].points.push_back(at(j1, k1));
      inner[1].along.push_back(double(k1) / double(j1 + k1));
      inner[2].points.push_back(at(j2, k2));
      inner[2].along.push_back(double(N - j2 - k2) / double(N - j2));
    }
  }
  for (int e = 0; e < 3; ++e) zip(edges[e], inner[e], out.triangles);
  out.segments = segments;
}

const MicroTriangulation& MicroPatterns::pattern(const std::array<std::uint32_t, 3>& segments) {
  ++clock_;
  for (std::size_t i = 0; i < patterns_.size(); ++i)
    if (patterns_[i].segments == segments) {
      lastUsed_[i] = clock_;
      return patterns_[i];
    }
  std::size_t slot = patterns_.size();
  if (slot < kPatterns) {
    patterns_.reserve(kPatterns);  // a pattern handed out stays where it is
    patterns_.emplace_back();
    lastUsed_.push_back(0);
  } else {
    slot = std::size_t(std::min_element(lastUsed_.begin(), lastUsed_.end()) - lastUsed_.begin());
  }
  // Rebuilt in place: the slot's buffers keep their room.
  triangulate(segments, patterns_[slot]);
  ++built_;
  lastUsed_[slot] = clock_;
  return patterns_[slot];
}

std::size_t MicroPatterns::bytes() const {
  std::size_t total = patterns_.capacity() * sizeof(MicroTriangulation) + lastUsed_.capacity() * sizeof(std::uint64_t);
  for (const MicroTriangulation& m : patterns_)
    total += m.vertices.capacity() * sizeof(MicroVertex) + m.triangles.capacity() * sizeof(m.triangles[0]);
  return total;
}

}  // namespace openfab::tessellate
