#pragma once
// The base surface of one object as the tessellator and the surface phase
// see it: the mesh's triangles with their vertices placed in printer
// millimetres, a normal per triangle corner, and, for every vertex and
// edge, the triangle that owns it.
//
// Ownership is what keeps displaced surfaces closed. A point on an edge or
// at a vertex is shared by several triangles, whose corner attributes (uv
// at a texture seam, normals at a crease) may differ; if each triangle fed
// the surface phase its own, the copies of the point would move apart and
// the displaced surface would crack. So a shared point is always described
// by its owner, the lowest-numbered triangle that has it: the same
// triangle, the same weights and therefore the same bits on every side.
// Vertices are told apart by position, not index: mesh readers duplicate a
// vertex where the surface is not a manifold there (two shells touching),
// and those copies are still one point.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/geometry/triangle_mesh.h"

namespace openfab::tessellate {

// A point of the base surface: barycentric weights of a triangle's corners.
struct SurfacePoint {
  std::uint32_t triangle = 0;
  glm::dvec3 weights{1.0, 0.0, 0.0};
};

class SurfaceFrames {
 public:
  // `placed` are the mesh's vertices in printer mm. Corner normals average
  // the faces around the vertex whose normals are within `creaseDegrees`
  // of the corner's own face, so curved surfaces displace smoothly while
  // creases stay sharp.
  SurfaceFrames(const geometry::TriangleMesh& mesh, std::vector<glm::dvec3> placed, double creaseDegrees = 60.0);

  const geometry::TriangleMesh& mesh() const { return mesh_; }
  std::size_t triangleCount() const { return mesh_.triangles.size(); }
  const glm::dvec3& vertex(std::uint32_t v) const { return placed_[v]; }
  const glm::dvec3& corner(std::uint32_t t, int c) const { return placed_[mesh_.triangles[t][c]]; }
  const glm::vec3& cornerNormal(std::uint32_t t, int c) const { return normals_[std::size_t(t) * 3 + c]; }
  // The point at corner c of t: the lowest index among vertices at its
  // position.
  std::uint32_t point(std::uint32_t t, int c) const { return point_[mesh_.triangles[t][c]]; }

  // The owner of point v, and of edge e (corner e to corner e+1) of t.
  std::uint32_t vertexOwner(std::uint32_t v) const { return vertexOwner_[v]; }
  std::uint32_t edgeOwner(std::uint32_t t, int e) const { return edgeOwner_[std::size_t(t) * 3 + e]; }

  // The corner of t that is point v, or -1.
  int cornerOf(std::uint32_t t, std::uint32_t v) const;

  glm::dvec3 position(const SurfacePoint& p) const;
  glm::vec3 normal(const SurfacePoint& p) const;  // unit length

  // A point on the edge from vertex a to vertex b at `t` measured from the
  // lower-numbered of the two: the same bits whichever way it is asked.
  static glm::dvec3 onEdge(const glm::dvec3& lower, const glm::dvec3& upper, double t) {
    return lower + (upper - lower) * t;
  }

 private:
  const geometry::TriangleMesh& mesh_;
  std::vector<glm::dvec3> placed_;
  std::vector<glm::vec3> normals_;
  std::vector<std::uint32_t> point_;
  std::vector<std::uint32_t> vertexOwner_;
  std::vector<std::uint32_t> edgeOwner_;
};

}  // namespace openfab::tessellate
