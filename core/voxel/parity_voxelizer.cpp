#include "core/voxel/parity_voxelizer.h"

#include <algorithm>
#include <cmath>

namespace openfab::voxel {
namespace {

using i64 = std::int64_t;
using i128 = Int128;

// Edge function of edge a->b at p in the (y, z) plane: positive when p is
// to the left, i.e. inside a counter-clockwise triangle.
inline i64 edge(i64 ay, i64 az, i64 by, i64 bz, i64 py, i64 pz) { return (by - ay) * (pz - az) - (bz - az) * (py - ay); }

// Top-left rule for a counter-clockwise triangle with y right and z up: a
// point exactly on an edge belongs to the triangle only if the edge is a
// left edge (going down) or a top edge (horizontal, going left).
inline bool topLeft(i64 ay, i64 az, i64 by, i64 bz) { return bz < az || (bz == az && by < ay); }

inline bool covers(i64 e, bool isTopLeft) { return e > 0 || (e == 0 && isTopLeft); }

// The y interval (fixed point) where the plane z = zc cuts the triangle,
// padded by a voxel so that the exact test below decides the ends.
void rowRange(const FixedTriangle& t, i64 zc, i64& yLo, i64& yHi) {
  double lo = 1e300, hi = -1e300;
  for (int e = 0; e < 3; ++e) {
    const double y0 = t.y[e], z0 = t.z[e], y1 = t.y[(e + 1) % 3], z1 = t.z[(e + 1) % 3];
    if ((z0 <= zc && zc <= z1) || (z1 <= zc && zc <= z0)) {
      const double y = z1 == z0 ? std::min(y0, y1) : y0 + (y1 - y0) * ((double(zc) - z0) / (z1 - z0));
      const double y2 = z1 == z0 ? std::max(y0, y1) : y;
      lo = std::min(lo, y);
      hi = std::max(hi, y2);
    }
  }
  yLo = static_cast<i64>(std::floor(lo)) - kSubdivisions;
  yHi = static_cast<i64>(std::ceil(hi)) + kSubdivisions;
}

// Appends the crossings of triangle t with the rows of `window`.
void crossTriangle(const FixedTriangle& t, const LayerWindow& window, i64 zc, std::vector<Crossing>& out) {
  if (window.layer < t.firstLayer || window.layer > t.lastLayer) return;
  i64 yLo, yHi;
  rowRange(t, zc, yLo, yHi);
  const i64 rowFirst = std::max<i64>(firstCentreAtOrAbove(yLo), window.rowLo);
  const i64 rowLast = std::min<i64>(lastCentreAtOrBelow(yHi), window.rowHi - 1);
  if (rowFirst > rowLast) return;

  const i64 y0 = t.y[0], y1 = t.y[1], y2 = t.y[2];
  const i64 z0 = t.z[0], z1 = t.z[1], z2 = t.z[2];
  const bool tl0 = topLeft(y1, z1, y2, z2);  // edge opposite vertex 0
  const bool tl1 = topLeft(y2, z2, y0, z0);
  const bool tl2 = topLeft(y0, z0, y1, z1);
  for (i64 row = rowFirst; row <= rowLast; ++row) {
    const i64 yc = VoxelFrame::centreFixed(row);
    const i64 w0 = edge(y1, z1, y2, z2, yc, zc);
    const i64 w1 = edge(y2, z2, y0, z0, yc, zc);
    const i64 w2 = edge(y0, z0, y1, z1, yc, zc);
    if (!covers(w0, tl0) || !covers(w1, tl1) || !covers(w2, tl2)) continue;
    // Hit at x = (w0 x0 + w1 x1 + w2 x2) / W; the first voxel column whose
    // centre (c*256 + 128) is at or beyond it is ceil((N - 128 W) / 256 W).
    const i128 W = i128(w0) + w1 + w2;
    const i128 N = i128(w0) * t.x[0] + i128(w1) * t.x[1] + i128(w2) * t.x[2];
    const i64 column = firstCentreAtOrAbove(N, W);
    out.push_back({static_cast<std::int32_t>(row), static_cast<std::int32_t>(column)});
  }
}

}  // namespace

void collectCrossings(std::span<const FixedTriangle> triangles, std::span<const std::uint32_t> candidates,
                      const LayerWindow& window, std::vector<Crossing>& out) {
  const i64 zc = VoxelFrame::centreFixed(window.layer);
  for (std::uint32_t index : candidates) crossTriangle(triangles[index], window, zc, out);
}


void collectCrossings(const FixedMesh& mesh, const LayerWindow& window, std::vector<Crossing>& out) {
  const i64 zc = VoxelFrame::centreFixed(window.layer);
  for (const auto& tri : mesh.triangles()) {
    const glm::i32vec3 a = mesh.vertex(tri[0]), b = mesh.vertex(tri[1]), c = mesh.vertex(tri[2]);
    // The triangle cuts the layer iff its z range holds the layer's centre.
    if (std::min({a.z, b.z, c.z}) > zc || std::max({a.z, b.z, c.z}) < zc) continue;
    FixedTriangle t = FixedMesh::unsnapped(a, b, c);
    t.firstLayer = t.lastLayer = window.layer;
    crossTriangle(t, window, zc, out);
  }
}

void crossingsToRuns(std::vector<Crossing>& crossings, const LayerWindow& window, std::vector<Run>& runs,
                     std::int64_t& openRows) {
  std::sort(crossings.begin(), crossings.end());
  for (std::size_t i = 0; i < crossings.size();) {
    std::size_t j = i;
    while (j < crossings.size() && crossings[j].row == crossings[i].row) ++j;
    if ((j - i) % 2 != 0) {
      ++openRows;
    } else {
      for (std::size_t k = i; k < j; k += 2) {
        const std::int32_t x0 = std::max(crossings[k].column, window.colLo);
        const std::int32_t x1 = std::min(crossings[k + 1].column, window.colHi);
        if (x0 < x1) runs.push_back({crossings[i].row, x0, x1});
      }
    }
    i = j;
  }
}

}  // namespace openfab::voxel
