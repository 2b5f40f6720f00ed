#pragma once
// Topology check of a triangle mesh: is it closed and manifold? Vertices are
// welded by exact position first, so soups (STL) and duplicated vertices
// (OpenMesh's import of complex edges) are judged by their geometry.
#include <cstdint>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace openfab::geometry {

struct MeshReport {
  std::int64_t triangles = 0;
  std::int64_t degenerateTriangles = 0;  // zero area after welding
  std::int64_t boundaryEdges = 0;        // used by exactly one triangle
  std::int64_t nonManifoldEdges = 0;     // used by more than two triangles
  bool closed() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
  std::string summary() const;
};

MeshReport checkMesh(const TriangleMesh& mesh);

}  // namespace openfab::geometry
