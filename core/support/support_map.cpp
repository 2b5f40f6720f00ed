#include "core/support/support_map.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

namespace openfab::support {
namespace {

using i64 = std::int64_t;
using i128 = voxel::Int128;

// A triangle snapped to the lattice, oriented counter-clockwise in (x, y).
struct TopTriangle {
  i64 x[3], y[3], z[3];
};

inline i64 edge(i64 ax, i64 ay, i64 bx, i64 by, i64 px, i64 py) { return (bx - ax) * (py - ay) - (by - ay) * (px - ax); }
inline bool topLeft(i64 ax, i64 ay, i64 bx, i64 by) { return by < ay || (by == ay && bx < ax); }
inline bool covers(i64 e, bool tl) { return e > 0 || (e == 0 && tl); }

std::vector<TopTriangle> snapTriangles(std::span<const std::array<glm::dvec3, 3>> in, const voxel::VoxelFrame& frame) {
  std::vector<TopTriangle> out;
  out.reserve(in.size());
  for (const auto& t : in) {
    TopTriangle s;
    for (int k = 0; k < 3; ++k) {
      s.x[k] = frame.toFixed(t[k].x, 0);
      s.y[k] = frame.toFixed(t[k].y, 1);
      s.z[k] = frame.toFixed(t[k].z, 2);
    }
    const i64 area2 = edge(s.x[0], s.y[0], s.x[1], s.y[1], s.x[2], s.y[2]);
    if (area2 == 0) continue;  // vertical: seen edge-on from above
    if (area2 < 0) {
      std::swap(s.x[1], s.x[2]);
      std::swap(s.y[1], s.y[2]);
      std::swap(s.z[1], s.z[2]);
    }
    out.push_back(s);
  }
  return out;
}

// One column's step along a row of a triangle, for the exact crossing
// without a division per column. Along the row the edge functions and the
// numerator N = w0 z0 + w1 z1 + w2 z2 grow by constants, and their sum,
// twice the area, is constant. The first centre at or above N / area is
// q = ceil(a / u), a = N - kHalfVoxel area, u = kSubdivisions area; kept
// as a = q u - r with 0 <= r < u, a step of a by da = dq u - dr moves q by
// dq and r by dr, less one u when r reaches it. All integer, so every
// column gets the value the exact division would give it.
struct RowStep {
  i64 w[3];  // edge functions' steps
  i128 area, unit;
  i64 first;   // dq
  i128 slack;  // dr
};

i64 floorDiv(i64 a, i64 b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }  // b > 0

// The columns [first, last] within [c0, c1] whose centres on row yc the
// triangle covers (top-left rule): each edge function is linear along the
// row, so each edge bounds the span on one side, found by one exact
// division rather than a test per column of the triangle's box (a fan of
// long thin triangles covers a small part of its boxes).
std::pair<i64, i64> coveredColumns(const TopTriangle& t, const bool tl[3], const RowStep& step, i64 yc, i64 c0, i64 c1) {
  const i64 xc = voxel::VoxelFrame::centreFixed(c0);
  const i64 w[3] = {edge(t.x[1], t.y[1], t.x[2], t.y[2], xc, yc), edge(t.x[2], t.y[2], t.x[0], t.y[0], xc, yc),
                    edge(t.x[0], t.y[0], t.x[1], t.y[1], xc, yc)};
  i64 lo = 0, hi = c1 - c0;
  for (int e = 0; e < 3; ++e) {
    // Covered at step k: w + k d >= m, with m 0 on a top-left edge, else 1.
    const i64 m = tl[e] ? 0 : 1, d = step.w[e];
    if (d > 0)
      lo = std::max(lo, -floorDiv(w[e] - m, d));
    else if (d < 0)
      hi = std::min(hi, floorDiv(w[e] - m, -d));
    else if (w[e] < m)
      return {1, 0};
  }
  return {c0 + lo, c0 + hi};
}

RowStep rowStep(const TopTriangle& t) {
  RowStep s;
  // edge(a, b, p) falls by (by - ay) per unit of px; a column is kSubdivisions.
  s.w[0] = -(t.y[2] - t.y[1]) * voxel::kSubdivisions;
  s.w[1] = -(t.y[0] - t.y[2]) * voxel::kSubdivisions;
  s.w[2] = -(t.y[1] - t.y[0]) * voxel::kSubdivisions;
  s.area = i128(edge(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2]));
  s.unit = voxel::kSubdivisions * s.area;
  const i128 da = i128(s.w[0]) * t.z[0] + i128(s.w[1]) * t.z[1] + i128(s.w[2]) * t.z[2];
  // dq = ceil(da / u): the exact rational rule with the half-voxel offset
  // added back, so that it cancels.
  s.first = voxel::firstCentreAtOrAbove(da + voxel::kHalfVoxel * s.area, s.area);
  s.slack = i128(s.first) * s.unit - da;
  return s;
}

}  // namespace

SupportMap::SupportMap(const voxel::VoxelFrame& frame, const ColumnWindow& window)
    : frame_(frame), window_(window), height_(std::size_t(window.width()) * window.height(), 0) {}

void SupportMap::addTriangles(std::span<const std::array<glm::dvec3, 3>> in) {
  const auto triangles = snapTriangles(in, frame_);
  // Bands of rows in parallel: each band owns its rows of the map, so no
  // two tasks write the same column and the result is deterministic.
  constexpr int kBand = 32;
  const int bands = (window_.height() + kBand - 1) / kBand;
  // Each band visits only the triangles whose rows reach it (binned in
  // order, so a band sees its triangles in input order).
  std::vector<std::vector<std::uint32_t>> inBand(std::max(bands, 0));
  for (std::uint32_t k = 0; k < triangles.size(); ++k) {
    const TopTriangle& t = triangles[k];
    const i64 r0 = voxel::firstCentreAtOrAbove(std::min({t.y[0], t.y[1], t.y[2]})) - window_.rowLo;
    const i64 r1 = voxel::lastCentreAtOrBelow(std::max({t.y[0], t.y[1], t.y[2]})) - window_.rowLo;
    for (i64 b = std::max<i64>(r0, 0) / kBand; b <= std::min<i64>(r1, window_.height() - 1) / kBand && r0 <= r1; ++b)
      inBand[b].push_back(k);
  }
  tbb::parallel_for(0, bands, [&](int band) {
    const i64 bandLo = window_.rowLo + i64(band) * kBand;
    const i64 bandHi = std::min<i64>(bandLo + kBand, window_.rowHi);
    for (std::uint32_t k : inBand[band]) {
      const TopTriangle& t = triangles[k];
      const i64 xMin = std::min({t.x[0], t.x[1], t.x[2]}), xMax = std::max({t.x[0], t.x[1], t.x[2]});
      const i64 yMin = std::min({t.y[0], t.y[1], t.y[2]}), yMax = std::max({t.y[0], t.y[1], t.y[2]});
      const i64 r0 = std::max(voxel::firstCentreAtOrAbove(yMin), bandLo);
      const i64 r1 = std::min(voxel::lastCentreAtOrBelow(yMax), bandHi - 1);
      const i64 c0 = std::max<i64>(voxel::firstCentreAtOrAbove(xMin), window_.colLo);
      const i64 c1 = std::min<i64>(voxel::lastCentreAtOrBelow(xMax), window_.colHi - 1);
      if (r0 > r1 || c0 > c1) continue;
      // The highest top the triangle can give a column: columns already at
      // or above it (under the dome's top, everywhere its bottom lies) keep
      // their height.
      const i64 highest = voxel::firstCentreAtOrAbove(std::max({t.z[0], t.z[1], t.z[2]}));
      if (highest <= 0) continue;  // a bottom face: every column is at 0 or above
      const bool tl[3] = {topLeft(t.x[1], t.y[1], t.x[2], t.y[2]), topLeft(t.x[2], t.y[2], t.x[0], t.y[0]),
                          topLeft(t.x[0], t.y[0], t.x[1], t.y[1])};
      const RowStep step = rowStep(t);
      for (i64 row = r0; row <= r1; ++row) {
        const i64 yc = voxel::VoxelFrame::centreFixed(row);
        const auto [first, last] = coveredColumns(t, tl, step, yc, c0, c1);
        if (first > last) continue;
        std::uint16_t* heights = height_.data() + std::size_t(row - window_.rowLo) * window_.width();
        // The layers strictly below the crossing are the height: up to the
        // first centre at or above it (the same voxel-centre rule as
        // voxelization), exactly for the span's first column, then stepped
        // along it (RowStep).
        const i64 xc = voxel::VoxelFrame::centreFixed(first);
        const i128 N = i128(edge(t.x[1], t.y[1], t.x[2], t.y[2], xc, yc)) * t.z[0] +
                       i128(edge(t.x[2], t.y[2], t.x[0], t.y[0], xc, yc)) * t.z[1] +
                       i128(edge(t.x[0], t.y[0], t.x[1], t.y[1], xc, yc)) * t.z[2];
        i64 layer = voxel::firstCentreAtOrAbove(N, step.area);
        i128 slack = i128(layer) * step.unit - (N - voxel::kHalfVoxel * step.area);
        for (i64 col = first; col <= last; ++col) {
          std::uint16_t& height = heights[col - window_.colLo];
          if (height < highest) height = std::max(height, static_cast<std::uint16_t>(std::clamp<i64>(layer, 0, kMaxLayers)));
          layer += step.first;
          slack += step.slack;
          if (slack >= step.unit) slack -= step.unit, layer -= 1;
        }
      }
    }
  });
}

bool SupportMap::couldRaise(const glm::dvec3& lo, const glm::dvec3& hi) const {
  const i64 c0 = std::max<i64>(voxel::firstCentreAtOrAbove(frame_.toFixed(lo.x, 0)), window_.colLo);
  const i64 c1 = std::min<i64>(voxel::lastCentreAtOrBelow(frame_.toFixed(hi.x, 0)), window_.colHi - 1);
  const i64 r0 = std::max<i64>(voxel::firstCentreAtOrAbove(frame_.toFixed(lo.y, 1)), window_.rowLo);
  const i64 r1 = std::min<i64>(voxel::lastCentreAtOrBelow(frame_.toFixed(hi.y, 1)), window_.rowHi - 1);
  // The greatest height anything in the box can give: the layers strictly
  // below its highest point.
  const i64 highest = voxel::firstCentreAtOrAbove(frame_.toFixed(hi.z, 2));
  for (i64 row = r0; row <= r1; ++row)
    for (i64 col = c0; col <= c1; ++col)
      if (height_[std::size_t(row - window_.rowLo) * window_.width() + (col - window_.colLo)] < highest) return true;
  return false;
}

std::int64_t SupportMap::fillLayer(std::int32_t layer, std::span<std::uint8_t> slots, std::uint8_t supportSlot) const {
  // Below the highest populated layer: layer + 1 < height. Heights are
  // 16-bit and a print has at most kMaxLayers layers, so `above` fits.
  const auto above = static_cast<std::uint16_t>(layer + 1);
  const std::uint16_t* __restrict height = height_.data();
  std::uint8_t* __restrict slot = slots.data();
  // Every slot is stored, filled or not: without a branch the loop
  // vectorizes (the branchy one was 4 % of the marble table, whose layers
  // are nearly all support below its top).
  std::int64_t filled = 0;
  for (std::size_t v = 0; v < slots.size(); ++v) {
    const bool fill = (slot[v] == 0) & (above < height[v]);
    slot[v] = fill ? supportSlot : slot[v];
    filled += fill;
  }
  return filled;
}

}  // namespace openfab::support
