#include "core/tessellate/micro_patch.h"

namespace openfab::tessellate {
namespace {

// A point on base edge e of t at `along` (from the edge's lower vertex),
// named by the edge's owner.
SurfacePoint onBaseEdge(const SurfaceFrames& frames, std::uint32_t t, int e, double along) {
  const std::uint32_t a = frames.point(t, e), b = frames.point(t, (e + 1) % 3);
  SurfacePoint p;
  p.triangle = frames.edgeOwner(t, e);
  p.weights = glm::dvec3(0.0);
  p.weights[frames.cornerOf(p.triangle, std::min(a, b))] = 1.0 - along;
  p.weights[frames.cornerOf(p.triangle, std::max(a, b))] = along;
  return p;
}

SurfacePoint cornerPoint(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& c) {
  if (c.corner >= 0) {
    const std::uint32_t v = frames.point(t, c.corner);
    SurfacePoint p;
    p.triangle = frames.vertexOwner(v);
    p.weights = glm::dvec3(0.0);
    p.weights[frames.cornerOf(p.triangle, v)] = 1.0;
    return p;
  }
  if (c.edge >= 0) return onBaseEdge(frames, t, c.edge, c.along);
  return {t, c.weights};
}

}  // namespace

void tessellatePatch(const SurfaceFrames& frames, const Patch& patch, double microEdge, MicroPatterns& patterns,
                     MicroPatch& out) {
  const std::uint32_t t = patch.triangle;
  const auto& c = patch.corners;
  std::array<std::uint32_t, 3> segments;
  for (int e = 0; e < 3; ++e) segments[e] = segmentsFor(patchEdgeLength(frames, t, c[e], c[(e + 1) % 3]), microEdge);
  const MicroTriangulation& pattern = patterns.pattern(segments);

  out.points.clear();
  out.points.reserve(pattern.vertices.size());
  for (const MicroVertex& v : pattern.vertices) {
    switch (v.kind) {
      case MicroVertex::Kind::Corner:
        out.points.push_back(cornerPoint(frames, t, c[v.index]));
        break;
      case MicroVertex::Kind::Edge: {
        // Counted from the edge's canonical end, so the neighbour sharing
        // this edge computes the very same parameter.
        const PatchCorner& a = c[v.index];
        const PatchCorner& b = c[(v.index + 1) % 3];
        const std::uint32_t n = segments[v.index];
        const int e = sharedBaseEdge(a, b);
        if (e >= 0) {
          const double ua = alongEdge(frames, t, e, a), ub = alongEdge(frames, t, e, b);
          const double lo = std::min(ua, ub), hi = std::max(ua, ub);
          const std::uint32_t j = ua < ub ? v.step : n - v.step;
          out.points.push_back(onBaseEdge(frames, t, e, lo + (hi - lo) * (double(j) / n)));
        } else {
          const bool forward = !canonicallyBefore(b, a);
          const PatchCorner& p = forward ? a : b;
          const PatchCorner& q = forward ? b : a;
          const std::uint32_t j = forward ? v.step : n - v.step;
          out.points.push_back({t, p.weights + (q.weights - p.weights) * (double(j) / n)});
        }
        break;
      }
      case MicroVertex::Kind::Interior:
        out.points.push_back({t, c[0].weights * v.weights[0] + c[1].weights * v.weights[1] + c[2].weights * v.weights[2]});
        break;
    }
  }
  out.triangles = pattern.triangles;
}

}  // namespace openfab::tessellate
