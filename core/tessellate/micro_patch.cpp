#include "core/tessellate/micro_patch.h"

#include <algorithm>
#include <optional>

namespace openfab::tessellate {
namespace {

// How points on base edge e of t are named: by the edge's owner, with
// weights at the owner's corners of the edge's lower- and higher-numbered
// vertex, so both triangles sharing the edge name a point alike.
struct BaseEdgeNaming {
  std::uint32_t owner;
  int loSlot, hiSlot;

  BaseEdgeNaming(const SurfaceFrames& frames, std::uint32_t t, int e) : owner(frames.edgeOwner(t, e)) {
    const std::uint32_t a = frames.point(t, e), b = frames.point(t, (e + 1) % 3);
    loSlot = frames.cornerOf(owner, std::min(a, b));
    hiSlot = frames.cornerOf(owner, std::max(a, b));
  }
  // The point at `along` from the edge's lower vertex.
  SurfacePoint at(double along) const {
    SurfacePoint p{owner, glm::dvec3(0.0)};
    p.weights[loSlot] = 1.0 - along;
    p.weights[hiSlot] = along;
    return p;
  }
};

SurfacePoint cornerPoint(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& c) {
  if (c.corner >= 0) {
    const std::uint32_t v = frames.point(t, c.corner);
    SurfacePoint p;
    p.triangle = frames.vertexOwner(v);
    p.weights = glm::dvec3(0.0);
    p.weights[frames.cornerOf(p.triangle, v)] = 1.0;
    return p;
  }
  if (c.edge >= 0) return BaseEdgeNaming(frames, t, c.edge).at(c.along);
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
    bool fromCorner;  // step j counts from patch corner `index`, else from the other end
    // On a base edge (else empty): how it names its points, and the
    // parameters of the patch edge's ends along it.
    std::optional<BaseEdgeNaming> base;
    double lo, hi;
    const PatchCorner *p, *q;  // inside t: from p to q
  };
  std::array<EdgeNaming, 3> naming;
  for (int i = 0; i < 3; ++i) {
    const PatchCorner& a = c[i];
    const PatchCorner& b = c[(i + 1) % 3];
    EdgeNaming& n = naming[i];
    if (const int e = sharedBaseEdge(a, b); e >= 0) {
      const double ua = alongEdge(frames, t, e, a), ub = alongEdge(frames, t, e, b);
      n.lo = std::min(ua, ub), n.hi = std::max(ua, ub);
      n.fromCorner = ua < ub;
      n.base.emplace(frames, t, e);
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
        if (n.base) {
          out.points.push_back(n.base->at(n.lo + (n.hi - n.lo) * (double(j) / segs)));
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
