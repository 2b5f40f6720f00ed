#include "core/fablet/patch_geometry.h"

#include <algorithm>
#include <bit>
#include <span>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace openfab::fablet {
namespace {

// Triangles per leaf: a few closest-point tests cost less than another
// level of boxes.
constexpr std::uint32_t kLeafTriangles = 4;

// A node is skipped when it cannot come nearer than the best so far less
// the tolerance. Squared box distances are compared with a squared limit;
// the slack covers their rounding.
float limitSquared(float best, float tolerance) {
  if (best == std::numeric_limits<float>::infinity()) return best;
  const float limit = std::max(best - tolerance, 0.0f);
  return limit * limit * (1.0f + 1e-5f) + 1e-12f;
}

}  // namespace

PatchGeometry::PatchGeometry(std::uint32_t triangle, const std::array<glm::vec3, 3>& flat,
                             const std::vector<glm::vec3>& base, std::vector<glm::vec3> positions,
                             std::vector<glm::vec3> weights, const std::vector<std::array<std::uint32_t, 3>>& triangles)
    : triangle_(triangle), positions_(std::move(positions)), weights_(std::move(weights)) {
  if (positions_.size() > 0xffff) throw std::length_error("PatchGeometry: more than 65535 micro vertices in a patch");
  triangles_.reserve(triangles.size());
  for (const auto& t : triangles)
    triangles_.push_back({std::uint16_t(t[0]), std::uint16_t(t[1]), std::uint16_t(t[2])});
  prism_.flat = {flat[0], flat[1], flat[2]};
  const glm::vec3 cross = glm::cross(flat[1] - flat[0], flat[2] - flat[0]);
  if (glm::length(cross) > 0) {
    prism_.normal = glm::normalize(cross);
    prism_.offset = glm::dot(prism_.normal, flat[0]);
    prism_.lo = std::numeric_limits<float>::infinity();
    prism_.hi = -prism_.lo;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
      const float h = glm::dot(prism_.normal, positions_[i]) - prism_.offset;
      prism_.lo = std::min(prism_.lo, h);
      prism_.hi = std::max(prism_.hi, h);
      const glm::vec3 d = positions_[i] - base[i];
      prism_.grow = std::max(prism_.grow, glm::length(d - glm::dot(d, prism_.normal) * prism_.normal));
    }
  }
  const auto n = static_cast<std::uint32_t>(triangles_.size());
  planes_.resize(n);
  std::vector<glm::vec3> centroids(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Corners k = corners(i);
    const glm::vec3 normal = glm::cross(k.b - k.a, k.c - k.a);
    const float length = glm::length(normal);
    planes_[i] = length > 0 ? glm::vec4(normal / length, glm::dot(normal / length, k.a)) : glm::vec4(0.0f);
    centroids[i] = (k.a + k.b + k.c) / 3.0f;
  }
  nodes_.reserve(2 * (n / kLeafTriangles + 1));
  nodes_.push_back({});
  if (n == 0) return;
  const MortonOrder morton = mortonOrder(centroids);
  build(0, 0, n, morton);
  // The tree was built over positions; put the triangles and their planes
  // in leaf order once.
  std::vector<std::array<std::uint16_t, 3>> leafTriangles(n);
  std::vector<glm::vec4> leafPlanes(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    leafTriangles[k] = triangles_[morton.order[k]];
    leafPlanes[k] = planes_[morton.order[k]];
  }
  triangles_ = std::move(leafTriangles);
  planes_ = std::move(leafPlanes);
}

PatchGeometry::MortonOrder PatchGeometry::mortonOrder(const std::vector<glm::vec3>& centroids) {
  // Ten bits per axis, interleaved x, y, z from the top bit down, on one
  // scale for all three axes: the longest side of the centroids' box
  // spans them. A patch is nearly flat, and a scale per axis would cut it
  // across its thin side as often as along the others (its search took
  // 11 % longer on the 3-inch Spikes).
  const auto n = static_cast<std::uint32_t>(centroids.size());
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (const glm::vec3& c : centroids) lo = glm::min(lo, c), hi = glm::max(hi, c);
  const glm::vec3 extent = hi - lo;
  const float longest = std::max({extent.x, extent.y, extent.z});
  // (Capped, so a denormal extent gives no infinite scale: 0 * inf is NaN.)
  const float scale = longest > 0 ? std::min(1023.0f / longest, 1e30f) : 0.0f;
  const auto spread = [](std::uint32_t v) {  // 10 bits to every third of 30
    v = (v | v << 16) & 0x030000ffu;
    v = (v | v << 8) & 0x0300f00fu;
    v = (v | v << 4) & 0x030c30c3u;
    return (v | v << 2) & 0x09249249u;
  };
  std::vector<std::uint32_t> codes(n), order(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const glm::uvec3 q = glm::uvec3(glm::clamp((centroids[i] - lo) * scale, 0.0f, 1023.0f));
    codes[i] = spread(q.x) << 2 | spread(q.y) << 1 | spread(q.z);
    order[i] = i;
  }
  // Least significant byte first, each pass stable, so equal codes keep
  // the triangles' order: the same tree on every run.
  std::vector<std::uint32_t> spareCodes(n), spareOrder(n);
  for (int shift = 0; shift < 32; shift += 8) {
    std::array<std::uint32_t, 257> start{};
    for (std::uint32_t c : codes) ++start[((c >> shift) & 0xffu) + 1];
    if (start[1 + ((codes[0] >> shift) & 0xffu)] == n) continue;  // one bucket: already in order
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t at = start[(codes[k] >> shift) & 0xffu]++;
      spareCodes[at] = codes[k];
      spareOrder[at] = order[k];
    }
    codes.swap(spareCodes);
    order.swap(spareOrder);
  }
  return {std::move(codes), std::move(order)};
}

void PatchGeometry::build(std::uint32_t node, std::uint32_t first, std::uint32_t count, const MortonOrder& morton) {
  const std::uint32_t end = first + count;
  if (count <= kLeafTriangles) {
    glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (std::uint32_t i = first; i < end; ++i) {
      const Corners k = corners(morton.order[i]);
      lo = glm::min(glm::min(lo, k.a), glm::min(k.b, k.c));
      hi = glm::max(glm::max(hi, k.a), glm::max(k.b, k.c));
    }
    nodes_[node] = {lo, first, hi, count};
    return;
  }
  // Split where the codes' highest differing bit turns on: a plane through
  // the Morton cell that holds the range, so each child is the part of the
  // range on one side. Equal codes split in the middle.
  const std::uint32_t a = morton.codes[first], b = morton.codes[end - 1];
  std::uint32_t half = count / 2;
  if (a != b) {
    const std::uint32_t bit = std::uint32_t(1) << (31 - std::countl_zero(a ^ b));
    const auto codes = std::span(morton.codes).subspan(first, count);
    half = static_cast<std::uint32_t>(
        std::partition_point(codes.begin(), codes.end(), [&](std::uint32_t c) { return (c & bit) == 0; }) -
        codes.begin());
  }
  // The two children are adjacent: an inner node stores the first. Its box
  // is theirs together (min and max are exact, so it is the box of its
  // triangles' corners).
  const auto child = static_cast<std::uint32_t>(nodes_.size());
  nodes_.resize(nodes_.size() + 2);
  build(child, first, half, morton);
  build(child + 1, first + half, count - half, morton);
  nodes_[node] = {glm::min(nodes_[child].lo, nodes_[child + 1].lo), child,
                  glm::max(nodes_[child].hi, nodes_[child + 1].hi), 0};
}

float PatchGeometry::prismDistance(const glm::vec3& p) const {
  if (prism_.normal == glm::vec3(0.0f)) return 0.0f;
  const float h = glm::dot(prism_.normal, p) - prism_.offset;
  const float gap = std::max({prism_.lo - h, h - prism_.hi, 0.0f});
  // In the plane: the distance from p's projection to the flat triangle,
  // less the growth. (Projecting first avoids the cancellation of
  // sqrt(|p - T|^2 - h^2) far from the patch.)
  const glm::vec3 q = p - h * prism_.normal;
  const float inPlane = NearestSurface::closestOnTriangle(q, prism_.flat.a, prism_.flat.b, prism_.flat.c).distance;
  const float lateral = std::max(inPlane - prism_.grow, 0.0f);
  // The slack covers the rounding of h and of the projection (coordinates
  // of a few hundred mm carry about 1e-5 mm).
  return std::max(std::sqrt(gap * gap + lateral * lateral) * (1.0f - 1e-5f) - 1e-4f, 0.0f);
}

float PatchGeometry::lowerBound(const glm::vec3& p, float beyond) const {
  const float box = std::sqrt(boxDistanceSquared(p, nodes_[0].lo, nodes_[0].hi));
  return box > beyond ? box : std::max(box, prismDistance(p));
}

void PatchGeometry::testInline(const glm::vec3& p, std::uint32_t patch, std::uint32_t micro, MicroHit& best,
                               float limit) const {
  const glm::vec4& plane = planes_[micro];
  // The plane is nearer than the triangle: if it cannot improve, neither can the triangle.
  if (std::abs(glm::dot(glm::vec3(plane), p) - plane.w) > limit) return;
  const Corners t = corners(micro);
  const NearestPoint h = NearestSurface::closestOnTriangle(p, t.a, t.b, t.c);
  if (best.improvedBy(h.distance, patch, micro)) best = {h.distance, patch, micro, h.point, h.weights};
}

void PatchGeometry::test(const glm::vec3& p, std::uint32_t patch, std::uint32_t micro, MicroHit& best,
                         float limit) const {
  testInline(p, patch, micro, best, limit);
}

void PatchGeometry::search(const glm::vec3& p, std::uint32_t patch, float tolerance, MicroHit& best,
                           float enough) const {
  if (triangles_.empty()) return;
  // Squared, as best.distance stands; it tightens as the search improves it.
  float limit = limitSquared(best.distance, tolerance);
  if (boxDistanceSquared(p, nodes_[0].lo, nodes_[0].hi) > limit) return;
  if (prismDistance(p) > std::sqrt(limit)) return;
  // Each entry keeps its box's squared distance, computed when its parent
  // ordered the children: the bound tightens while it waits, so it is
  // compared again when it comes off the stack.
  struct Entry {
    std::uint32_t node;
    float distance2;
  };
  // A path down the tree has at most 30 splits by code bit and 15 by
  // count (a patch's 65535 vertices make fewer than 2^17 triangles, four a
  // leaf), and the stack holds one waiting child per level besides the top.
  Entry stack[64];
  int top = 0;
  stack[top++] = {0, 0.0f};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.distance2 > limit) continue;
    const Node& n = nodes_[e.node];
    if (n.count > 0) {
      float bound = std::sqrt(limit);
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
        const float before = best.distance;
        testInline(p, patch, i, best, bound);
        if (best.distance != before) {
          if (best.distance < enough) return;
          limit = limitSquared(best.distance, tolerance);
          bound = std::sqrt(limit);
        }
      }
      continue;
    }
    // Nearer child last, so it is searched first and tightens the bound; a
    // child already out of reach is not pushed.
    const float d0 = boxDistanceSquared(p, nodes_[n.first].lo, nodes_[n.first].hi);
    const float d1 = boxDistanceSquared(p, nodes_[n.first + 1].lo, nodes_[n.first + 1].hi);
    const Entry nearer = d0 <= d1 ? Entry{n.first, d0} : Entry{n.first + 1, d1};
    const Entry farther = d0 <= d1 ? Entry{n.first + 1, d1} : Entry{n.first, d0};
    if (farther.distance2 <= limit) stack[top++] = farther;
    if (nearer.distance2 <= limit) stack[top++] = nearer;
  }
}

NearestPoint PatchGeometry::resolve(const MicroHit& hit) const {
  const auto& t = triangles_[hit.micro];
  NearestPoint out;
  out.point = hit.point;
  out.distance = hit.distance;
  out.triangle = triangle_;
  out.weights = hit.weights.x * weights_[t[0]] + hit.weights.y * weights_[t[1]] + hit.weights.z * weights_[t[2]];
  return out;
}

std::size_t PatchGeometry::bytes() const {
  return sizeof(*this) + (positions_.capacity() + weights_.capacity()) * sizeof(glm::vec3) +
         triangles_.capacity() * sizeof(triangles_[0]) + planes_.capacity() * sizeof(glm::vec4) +
         nodes_.capacity() * sizeof(Node);
}

}  // namespace openfab::fablet
