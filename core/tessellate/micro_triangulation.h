#pragma once
// The micropolygon pattern of one triangular patch (thesis §4.2): given how
// many segments each of its three edges is cut into, the micro vertices (as
// barycentric weights of the patch corners) and the micro triangles.
//
// Edge e runs from corner e to corner (e + 1) % 3 and is cut into
// segments[e] equal pieces. The inside is a regular grid of level
// N = max(segments); a ring of strips stitches the grid's outer row to each
// edge's own points. An edge's points therefore depend on its segment count
// alone, which is what lets two patches that share an edge cut it the same
// way (no T-junctions, no cracks). Micro triangles keep the patch's winding.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace openfab::tessellate {

struct MicroVertex {
  enum class Kind : std::uint8_t { Corner, Edge, Interior };
  Kind kind = Kind::Interior;
  std::uint8_t index = 0;  // the corner, or the edge
  std::uint32_t step = 0;  // Edge: point `step` of segments[index], counted from corner `index`
  glm::dvec3 weights{0.0};
};

struct MicroTriangulation {
  std::vector<MicroVertex> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // The segment counts it was made for (none yet: all zero).
  std::array<std::uint32_t, 3> segments{};
};

// Segments an edge of length `length` is cut into so that none is longer
// than `target` (at least one).
std::uint32_t segmentsFor(double length, double target);

// Fills `out` (cleared first), unless it already holds the pattern of
// these segment counts: neighbouring patches of a base triangle mostly
// share them. Every segment count must be >= 1.
void triangulate(const std::array<std::uint32_t, 3>& segments, MicroTriangulation& out);

}  // namespace openfab::tessellate
