#include "core/tessellate/patches.h"

#include <stdexcept>

#include <glm/geometric.hpp>

namespace openfab::tessellate {
namespace {

// Splits that deep without converging mean a broken edge length.
constexpr int kMaxSplitDepth = 60;

// The two vertices of base edge e of t, lower-numbered first.
std::array<std::uint32_t, 2> edgeVertices(const SurfaceFrames& frames, std::uint32_t t, int e) {
  const std::uint32_t a = frames.point(t, e), b = frames.point(t, (e + 1) % 3);
  return {std::min(a, b), std::max(a, b)};
}

// The point on base edge e at `along` (from its lower vertex).
PatchCorner edgePoint(const SurfaceFrames& frames, std::uint32_t t, int e, double along) {
  const auto [lo, hi] = edgeVertices(frames, t, e);
  PatchCorner c;
  c.edge = static_cast<std::int8_t>(e);
  c.along = along;
  c.weights[frames.cornerOf(t, lo)] = 1.0 - along;
  c.weights[frames.cornerOf(t, hi)] = along;
  return c;
}

PatchCorner midpoint(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& a, const PatchCorner& b) {
  const int e = sharedBaseEdge(a, b);
  if (e >= 0) return edgePoint(frames, t, e, 0.5 * (alongEdge(frames, t, e, a) + alongEdge(frames, t, e, b)));
  PatchCorner m;
  m.weights = 0.5 * (a.weights + b.weights);
  return m;
}

void splitDown(const SurfaceFrames& frames, const Patch& patch, double maxEdge, int depth, std::vector<Patch>& out) {
  Pieces pieces;
  const int count = splitOnce(frames, patch, maxEdge, depth, pieces);
  if (count == 0) out.push_back(patch);
  for (int i = 0; i < count; ++i) splitDown(frames, pieces[i], maxEdge, depth + 1, out);
}

}  // namespace

int splitOnce(const SurfaceFrames& frames, const Patch& patch, double maxEdge, int depth, Pieces& out) {
  if (depth > kMaxSplitDepth) throw std::logic_error("tessellation: patch splitting did not converge");
  const auto& c = patch.corners;
  bool longEdge[3];
  int count = 0;
  for (int e = 0; e < 3; ++e) count += longEdge[e] = patchEdgeLength(frames, patch.triangle, c[e], c[(e + 1) % 3]) > maxEdge;
  if (count == 0) return 0;
  int made = 0;
  auto make = [&](const PatchCorner& p, const PatchCorner& q, const PatchCorner& r) {
    out[made++] = Patch{patch.triangle, {p, q, r}};
  };
  PatchCorner mid[3];
  for (int e = 0; e < 3; ++e)
    if (longEdge[e]) mid[e] = midpoint(frames, patch.triangle, c[e], c[(e + 1) % 3]);
  if (count == 3) {
    make(c[0], mid[0], mid[2]);
    make(mid[0], c[1], mid[1]);
    make(mid[2], mid[1], c[2]);
    make(mid[0], mid[1], mid[2]);
    return made;
  }
  // Rotate so the split edges come first: with one, edge 0; with two,
  // edges 0 and 1.
  int r = 0;
  if (count == 1) r = longEdge[0] ? 0 : longEdge[1] ? 1 : 2;
  else r = !longEdge[2] ? 0 : !longEdge[0] ? 1 : 2;
  const PatchCorner& A = c[r];
  const PatchCorner& B = c[(r + 1) % 3];
  const PatchCorner& C = c[(r + 2) % 3];
  const PatchCorner& m0 = mid[r];
  if (count == 1) {
    make(A, m0, C);
    make(m0, B, C);
    return made;
  }
  const PatchCorner& m1 = mid[(r + 1) % 3];
  make(m0, B, m1);
  // The quad A m0 m1 C, cut along its shorter diagonal.
  if (patchEdgeLength(frames, patch.triangle, A, m1) <= patchEdgeLength(frames, patch.triangle, m0, C)) {
    make(A, m0, m1);
    make(A, m1, C);
  } else {
    make(A, m0, C);
    make(m0, m1, C);
  }
  return made;
}

int sharedBaseEdge(const PatchCorner& a, const PatchCorner& b) {
  auto on = [](const PatchCorner& p, int e) { return p.edge == e || p.corner == e || p.corner == (e + 1) % 3; };
  for (int e = 0; e < 3; ++e)
    if (on(a, e) && on(b, e)) return e;
  return -1;
}

double alongEdge(const SurfaceFrames& frames, std::uint32_t t, int e, const PatchCorner& c) {
  if (c.corner < 0) return c.along;
  const auto [lo, hi] = edgeVertices(frames, t, e);
  return frames.point(t, c.corner) == lo ? 0.0 : 1.0;
}

bool canonicallyBefore(const PatchCorner& a, const PatchCorner& b) {
  for (int k = 0; k < 3; ++k)
    if (a.weights[k] != b.weights[k]) return a.weights[k] < b.weights[k];
  return false;
}

double patchEdgeLength(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& a, const PatchCorner& b) {
  const int e = sharedBaseEdge(a, b);
  if (e >= 0) {
    // From the edge's own parameters, so both triangles get the same bits.
    const double u = alongEdge(frames, t, e, a), v = alongEdge(frames, t, e, b);
    PatchCorner lo = edgePoint(frames, t, e, std::min(u, v)), hi = edgePoint(frames, t, e, std::max(u, v));
    return glm::length(cornerPosition(frames, t, hi) - cornerPosition(frames, t, lo));
  }
  const bool swap = canonicallyBefore(b, a);
  return glm::length(cornerPosition(frames, t, swap ? a : b) - cornerPosition(frames, t, swap ? b : a));
}

glm::dvec3 cornerPosition(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& c) {
  if (c.corner >= 0) return frames.corner(t, c.corner);
  if (c.edge >= 0) {
    const auto [lo, hi] = edgeVertices(frames, t, c.edge);
    return SurfaceFrames::onEdge(frames.vertex(lo), frames.vertex(hi), c.along);
  }
  return frames.position({t, c.weights});
}

std::array<glm::dvec3, 3> patchCorners(const SurfaceFrames& frames, const Patch& p) {
  return {cornerPosition(frames, p.triangle, p.corners[0]), cornerPosition(frames, p.triangle, p.corners[1]),
          cornerPosition(frames, p.triangle, p.corners[2])};
}

geometry::Box3 patchBox(const SurfaceFrames& frames, const Patch& p) {
  geometry::Box3 b;
  for (const glm::dvec3& c : patchCorners(frames, p)) b.extend(c);
  return b;
}

Patch wholeTriangle(std::uint32_t t) {
  Patch base;
  base.triangle = t;
  for (int k = 0; k < 3; ++k) {
    base.corners[k].corner = static_cast<std::int8_t>(k);
    base.corners[k].weights[k] = 1.0;
  }
  return base;
}

void splitTriangle(const SurfaceFrames& frames, std::uint32_t t, double maxEdge, std::vector<Patch>& out) {
  splitDown(frames, wholeTriangle(t), maxEdge, 0, out);
}

}  // namespace openfab::tessellate
