#pragma once
// Base triangles cut into patches no longer than a given edge length, the
// unit the tessellator streams and caches (thesis §6.1: tessellated
// primitives that straddle slabs are cached). A patch is small enough that
// its micropolygons fit a cache entry and its height a few slabs.
//
// Edges are split at their midpoints iff they are longer than the limit, a
// decision that depends on the edge alone (red-green refinement), so two
// triangles that share an edge split it at the same points. Points on a
// base edge are kept as the parameter along the edge measured from its
// lower-numbered vertex: halving keeps it exact, and both sides agree on it
// bit for bit.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tessellate/surface_frames.h"

namespace openfab::tessellate {

struct PatchCorner {
  glm::dvec3 weights{0.0};  // in the base triangle
  std::int8_t corner = -1;  // the base corner it is, or -1
  std::int8_t edge = -1;    // the base edge it lies inside, or -1
  double along = 0.0;       // on `edge`: from the edge's lower-numbered vertex
};

struct Patch {
  std::uint32_t triangle = 0;
  std::array<PatchCorner, 3> corners;
};

// The base edge both corners lie on (a base corner lies on its two edges),
// or -1.
int sharedBaseEdge(const PatchCorner& a, const PatchCorner& b);

// The parameter of a corner along base edge e of triangle t (0 or 1 for a
// base corner), measured from the edge's lower-numbered vertex.
double alongEdge(const SurfaceFrames& frames, std::uint32_t t, int e, const PatchCorner& c);

// The position of a patch corner, computed the way every triangle that
// shares it would compute it.
glm::dvec3 cornerPosition(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& c);

// A patch's three corners, and their box, as cornerPosition gives them.
std::array<glm::dvec3, 3> patchCorners(const SurfaceFrames& frames, const Patch& p);
geometry::Box3 patchBox(const SurfaceFrames& frames, const Patch& p);

// The length of the patch edge from a to b, the same whichever patch asks.
double patchEdgeLength(const SurfaceFrames& frames, std::uint32_t t, const PatchCorner& a, const PatchCorner& b);

// Whether a comes before b in an edge's canonical direction (lexicographic
// weights), for edges inside a base triangle.
bool canonicallyBefore(const PatchCorner& a, const PatchCorner& b);

// Base triangle t as one patch.
Patch wholeTriangle(std::uint32_t t);

// Splits p once, halving its edges longer than `maxEdge` (mm), into 2 to
// 4 pieces, and returns how many; 0 when no edge is that long. A patch's
// pieces depend only on the patch, so splitting can stop at any patch and
// go on later (DisplacedSurface splits lazily, by height). `depth` is how
// many splits made p: past 60, a broken edge length kept it from
// converging, and it throws std::logic_error.
using Pieces = std::array<Patch, 4>;
int splitOnce(const SurfaceFrames& frames, const Patch& p, double maxEdge, int depth, Pieces& out);

// Appends the patches of base triangle t, none with an edge longer than
// `maxEdge` (mm): splitOnce applied depth first.
void splitTriangle(const SurfaceFrames& frames, std::uint32_t t, double maxEdge, std::vector<Patch>& out);

}  // namespace openfab::tessellate
