#include "core/tessellate/micro_patch.h"

#include <algorithm>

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

  // How each patch edge names its points, worked out once per edge rather
  // than for each of its points (per point it was a third of the
  // tessellation). Points are counted from the edge's canonical end, so
  // the neighbour sharing the edge computes the very same parameters.
  struct EdgeNaming {
    int baseEdge;        // the base edge it lies on, or -1 (inside t)
    bool fromCorner;     // step j counts from patch corner `index`, else from the other end
    // On a base edge: the parameters of its ends, the edge's owner and the
    // owner's corners at the edge's lower- and higher-numbered vertex.
    double lo, hi;
    std::uint32_t owner;
    int loSlot, hiSlot;
    const PatchCorner *p, *q;  // inside t: from p to q
  };
  std::array<EdgeNaming, 3> naming;
  for (int i = 0; i < 3; ++i) {
    const PatchCorner& a = c[i];
    const PatchCorner& b = c[(i + 1) % 3];
    EdgeNaming& n = naming[i];
    n.baseEdge = sharedBaseEdge(a, b);
    if (n.baseEdge >= 0) {
      const double ua = alongEdge(frames, t, n.baseEdge, a), ub = alongEdge(frames, t, n.baseEdge, b);
      n.lo = std::min(ua, ub), n.hi = std::max(ua, ub);
      n.fromCorner = ua < ub;
      const std::uint32_t va = frames.point(t, n.baseEdge), vb = frames.point(t, (n.baseEdge + 1) % 3);
      n.owner = frames.edgeOwner(t, n.baseEdge);
      n.loSlot = frames.cornerOf(n.owner, std::min(va, vb));
      n.hiSlot = frames.cornerOf(n.owner, std::max(va, vb));
    } else {
      n.fromCorner = !canonicallyBefore(b, a);
      n.p = n.fromCorner ? &a : &b;
      n.q = n.fromCorner ? &b : &a;
    }
  }

  out.points.clear();
  out.points.reserve(pattern.vertices.size());
  for (const MicroVertex& v : pattern.vertices) {
    switch (v.kind) {
      case MicroVertex::Kind::Corner:
        out.points.push_back(cornerPoint(frames, t, c[v.index]));
        break;
      case MicroVertex::Kind::Edge: {
        const EdgeNaming& n = naming[v.index];
        const std::uint32_t segs = segments[v.index];
        const std::uint32_t j = n.fromCorner ? v.step : segs - v.step;
        if (n.baseEdge >= 0) {
          // As onBaseEdge names it, term by term.
          const double along = n.lo + (n.hi - n.lo) * (double(j) / segs);
          SurfacePoint p{n.owner, glm::dvec3(0.0)};
          p.weights[n.loSlot] = 1.0 - along;
          p.weights[n.hiSlot] = along;
          out.points.push_back(p);
        } else {
          out.points.push_back({t, n.p->weights + (n.q->weights - n.p->weights) * (double(j) / segs)});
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
