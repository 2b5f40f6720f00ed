#include "core/tessellate/surface_frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <glm/geometric.hpp>

namespace openfab::tessellate {

SurfaceFrames::SurfaceFrames(const geometry::TriangleMesh& mesh, std::vector<glm::dvec3> placed, double creaseDegrees)
    : mesh_(mesh), placed_(std::move(placed)) {
  const std::size_t T = mesh.triangles.size();
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  // Points: vertices with bit-identical positions are one.
  point_.resize(placed_.size());
  {
    std::vector<std::uint32_t> byPosition(placed_.size());
    for (std::uint32_t v = 0; v < byPosition.size(); ++v) byPosition[v] = v;
    auto key = [&](std::uint32_t v) { return std::tuple(placed_[v].x, placed_[v].y, placed_[v].z); };
    std::sort(byPosition.begin(), byPosition.end(), [&](auto a, auto b) { return std::tuple(key(a), a) < std::tuple(key(b), b); });
    for (std::size_t i = 0; i < byPosition.size(); ++i)
      point_[byPosition[i]] = i > 0 && key(byPosition[i]) == key(byPosition[i - 1]) ? point_[byPosition[i - 1]] : byPosition[i];
  }

  // Face normals weighted by area (the cross product's length).
  std::vector<glm::dvec3> face(T);
  for (std::size_t t = 0; t < T; ++t)
    face[t] = glm::cross(corner(t, 1) - corner(t, 0), corner(t, 2) - corner(t, 0));

  // Triangles around each vertex, in increasing order (CSR).
  std::vector<std::uint32_t> start(placed_.size() + 1, 0);
  for (std::uint32_t t = 0; t < T; ++t)
    for (int c = 0; c < 3; ++c) ++start[point(t, c) + 1];
  for (std::size_t v = 0; v < placed_.size(); ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> around(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t t = 0; t < T; ++t)
    for (int c = 0; c < 3; ++c) around[fill[point(t, c)]++] = t;

  vertexOwner_.assign(placed_.size(), kNone);
  for (std::size_t v = 0; v < placed_.size(); ++v)
    if (start[v] < start[v + 1]) vertexOwner_[v] = around[start[v]];

  const double cosCrease = std::cos(creaseDegrees * 3.14159265358979323846 / 180.0);
  normals_.resize(T * 3);
  for (std::uint32_t t = 0; t < T; ++t) {
    const glm::dvec3 own = glm::length(face[t]) > 0 ? glm::normalize(face[t]) : glm::dvec3(0, 0, 1);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = point(t, c);
      glm::dvec3 sum(0.0);
      for (std::uint32_t k = start[v]; k < start[v + 1]; ++k) {
        const glm::dvec3& f = face[around[k]];
        const double len = glm::length(f);
        if (len > 0 && glm::dot(f / len, own) >= cosCrease) sum += f;
      }
      normals_[std::size_t(t) * 3 + c] = glm::vec3(glm::length(sum) > 0 ? glm::normalize(sum) : own);
    }
  }

  // Edge owners: sort the (lower vertex, upper vertex, triangle) of every
  // edge; the first triangle of each run of equal edges owns it.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint8_t>> edges;
  edges.reserve(T * 3);
  for (std::uint32_t t = 0; t < T; ++t)
    for (std::uint8_t e = 0; e < 3; ++e) {
      const std::uint32_t a = point(t, e), b = point(t, (e + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b), t, e);
    }
  std::sort(edges.begin(), edges.end());
  edgeOwner_.resize(T * 3);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i]))
      ++j;
    for (std::size_t k = i; k < j; ++k)
      edgeOwner_[std::size_t(std::get<2>(edges[k])) * 3 + std::get<3>(edges[k])] = std::get<2>(edges[i]);
    i = j;
  }
}

int SurfaceFrames::cornerOf(std::uint32_t t, std::uint32_t v) const {
  for (int c = 0; c < 3; ++c)
    if (point(t, c) == v) return c;
  return -1;
}

glm::dvec3 SurfaceFrames::position(const SurfacePoint& p) const {
  return corner(p.triangle, 0) * p.weights[0] + corner(p.triangle, 1) * p.weights[1] +
         corner(p.triangle, 2) * p.weights[2];
}

glm::vec3 SurfaceFrames::normal(const SurfacePoint& p) const {
  const glm::vec3 n = cornerNormal(p.triangle, 0) * float(p.weights[0]) +
                      cornerNormal(p.triangle, 1) * float(p.weights[1]) +
                      cornerNormal(p.triangle, 2) * float(p.weights[2]);
  const float len = glm::length(n);
  return len > 0 ? n / len : cornerNormal(p.triangle, 0);
}

}  // namespace openfab::tessellate
