#pragma once
// The indexed triangle mesh every mesh file is read into. Quads and polygons
// are fanned into triangles when read; positions are in millimetres of the
// shape's own coordinate system, before the object transform.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace openfab::geometry {

struct Box3 {
  glm::dvec3 lo{1e300, 1e300, 1e300};
  glm::dvec3 hi{-1e300, -1e300, -1e300};
  bool empty() const { return lo.x > hi.x; }
  void extend(const glm::dvec3& p);
  void extend(const Box3& b);
  glm::dvec3 size() const { return empty() ? glm::dvec3(0) : hi - lo; }
};

// A named material carried by the mesh file itself (3MF base materials).
struct FileMaterial {
  std::string name;
  std::array<std::uint8_t, 3> color{200, 200, 200};
};

struct TriangleMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Per triangle: index into `fileMaterials`, or -1. Empty when the file
  // has no materials.
  std::vector<std::int32_t> triangleMaterial;
  std::vector<FileMaterial> fileMaterials;

  Box3 bounds() const;
  // Volume enclosed by a closed, consistently oriented mesh (divergence
  // theorem); the absolute value is returned so orientation does not matter.
  double enclosedVolume() const;
};

}  // namespace openfab::geometry
