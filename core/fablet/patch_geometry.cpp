#include "core/fablet/patch_geometry.h"

#include <algorithm>
#include <numeric>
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
  std::vector<glm::vec3> centroids(n);
  planes_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Corners k = corners(i);
    const glm::vec3 normal = glm::cross(k.b - k.a, k.c - k.a);
    const float length = glm::length(normal);
    planes_[i] = length > 0 ? glm::vec4(normal / length, glm::dot(normal / length, k.a)) : glm::vec4(0.0f);
    centroids[i] = (k.a + k.b + k.c) / 3.0f;
  }
  nodes_.reserve(2 * (n / kLeafTriangles + 1));
  nodes_.push_back({});
  if (n > 0) build(0, 0, n, centroids);
}

void PatchGeometry::build(std::uint32_t node, std::uint32_t first, std::uint32_t count,
                          std::vector<glm::vec3>& centroids) {
  glm::vec3 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  glm::vec3 clo = lo, chi = hi;
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Corners k = corners(i);
    for (const glm::vec3& v : {k.a, k.b, k.c}) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    clo = glm::min(clo, centroids[i]);
    chi = glm::max(chi, centroids[i]);
  }
  nodes_[node] = {lo, first, hi, count};
  if (count <= kLeafTriangles) return;

  // Median split along the centroids' longest side; ties by index keep
  // the tree the same on every run.
  const glm::vec3 extent = chi - clo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), first);
  const std::uint32_t half = count / 2;
  std::nth_element(order.begin(), order.begin() + half, order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return centroids[a][axis] < centroids[b][axis] || (centroids[a][axis] == centroids[b][axis] && a < b);
  });
  std::vector<std::array<std::uint16_t, 3>> tris(count);
  std::vector<glm::vec4> planes(count);
  std::vector<glm::vec3> cents(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    tris[k] = triangles_[order[k]];
    planes[k] = planes_[order[k]];
    cents[k] = centroids[order[k]];
  }
  std::copy(tris.begin(), tris.end(), triangles_.begin() + first);
  std::copy(planes.begin(), planes.end(), planes_.begin() + first);
  std::copy(cents.begin(), cents.end(), centroids.begin() + first);

  // The two children are adjacent: an inner node stores the first.
  const auto child = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].first = child;
  nodes_[node].count = 0;
  nodes_.resize(nodes_.size() + 2);
  build(child, first, half, centroids);
  build(child + 1, first + half, count - half, centroids);
}

float PatchGeometry::boxDistanceSquared(const glm::vec3& p, const glm::vec3& lo, const glm::vec3& hi) {
  const glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return glm::dot(d, d);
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

float PatchGeometry::lowerBound(const glm::vec3& p) const {
  return std::max(std::sqrt(boxDistanceSquared(p, nodes_[0].lo, nodes_[0].hi)), prismDistance(p));
}

void PatchGeometry::test(const glm::vec3& p, std::uint32_t patch, std::uint32_t micro, MicroHit& best,
                         float limit) const {
  const glm::vec4& plane = planes_[micro];
  // The plane is nearer than the triangle: if it cannot improve, neither can the triangle.
  if (std::abs(glm::dot(glm::vec3(plane), p) - plane.w) > limit) return;
  const Corners t = corners(micro);
  const NearestPoint h = NearestSurface::closestOnTriangle(p, t.a, t.b, t.c);
  if (best.improvedBy(h.distance, patch, micro)) best = {h.distance, patch, micro, h.point, h.weights};
}

void PatchGeometry::search(const glm::vec3& p, std::uint32_t patch, float tolerance, MicroHit& best) const {
  if (triangles_.empty()) return;
  const float limit2 = limitSquared(best.distance, tolerance);
  if (boxDistanceSquared(p, nodes_[0].lo, nodes_[0].hi) > limit2) return;
  if (prismDistance(p) > std::sqrt(limit2)) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (boxDistanceSquared(p, n.lo, n.hi) > limitSquared(best.distance, tolerance)) continue;
    if (n.count > 0) {
      for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
        test(p, patch, i, best, std::sqrt(limitSquared(best.distance, tolerance)));
      continue;
    }
    // Nearer child last, so it is searched first and tightens the bound.
    const float d0 = boxDistanceSquared(p, nodes_[n.first].lo, nodes_[n.first].hi);
    const float d1 = boxDistanceSquared(p, nodes_[n.first + 1].lo, nodes_[n.first + 1].hi);
    stack[top++] = d0 <= d1 ? n.first + 1 : n.first;
    stack[top++] = d0 <= d1 ? n.first : n.first + 1;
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
