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

// Fills `out` (cleared first) with the pattern of these segment counts.
// Every segment count must be >= 1.
void triangulate(const std::array<std::uint32_t, 3>& segments, MicroTriangulation& out);

// The patterns of the segment counts asked for last, up to kPatterns of
// them, least recently used out first. A patch's counts are mostly those
// of one of the few dozen patches tessellated before it: of the 3-inch
// Spikes' 63,000 patches (1,029 different counts), 64 % find theirs among
// the last 32, where only 10 % found them in the one pattern kept before,
// and triangulating was 3.4 % of the run's instructions. One per thread
// (by arena slot: displaced_patches.h, PatternsPerThread).
class MicroPatterns {
 public:
  static constexpr std::size_t kPatterns = 32;

  const MicroTriangulation& pattern(const std::array<std::uint32_t, 3>& segments);
  // Held in the patterns' buffers.
  std::size_t bytes() const;
  // Patterns triangulated so far (for tests of the cache).
  std::uint64_t built() const { return built_; }

 private:
  std::vector<MicroTriangulation> patterns_;
  std::vector<std::uint64_t> lastUsed_;  // of patterns_
  std::uint64_t clock_ = 0;
  std::uint64_t built_ = 0;
};

}  // namespace openfab::tessellate
