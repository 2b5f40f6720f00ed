#include "core/geometry/mesh_check.h"

#include <algorithm>
#include <map>
#include <vector>

#include <glm/geometric.hpp>

namespace openfab::geometry {

std::string MeshReport::summary() const {
  if (closed()) return "closed, " + std::to_string(triangles) + " triangles";
  return std::to_string(boundaryEdges) + " boundary edges, " + std::to_string(nonManifoldEdges) +
         " non-manifold edges, " + std::to_string(triangles) + " triangles";
}

MeshReport checkMesh(const TriangleMesh& mesh) {
  // Weld by exact position so the check does not depend on how the file
  // indexed its vertices.
  std::vector<std::uint32_t> order(mesh.positions.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const auto& p = mesh.positions[a];
    const auto& q = mesh.positions[b];
    return p.x != q.x ? p.x < q.x : p.y != q.y ? p.y < q.y : p.z < q.z;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> weld(mesh.positions.size());
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && less(order[i - 1], order[i])) ++id;
    weld[order[i]] = id;
  }

  MeshReport report;
  report.triangles = static_cast<std::int64_t>(mesh.triangles.size());
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    const std::uint32_t v[3] = {weld[t[0]], weld[t[1]], weld[t[2]]};
    const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                    mesh.positions[t[2]] - mesh.positions[t[0]]);
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || glm::dot(n, n) == 0.0) {
      ++report.degenerateTriangles;
      continue;
    }
    for (int e = 0; e < 3; ++e) {
      std::uint64_t a = v[e], b = v[(e + 1) % 3];
      if (a > b) std::swap(a, b);
      edges.push_back(a << 32 | b);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const std::size_t uses = j - i;
    if (uses == 1) ++report.boundaryEdges;
    if (uses > 2) ++report.nonManifoldEdges;
    i = j;
  }
  return report;
}

}  // namespace openfab::geometry
