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
  // Whether `b` lies inside this box (faces included).
  bool contains(const Box3& b) const {
    return !empty() && b.lo.x >= lo.x && b.lo.y >= lo.y && b.lo.z >= lo.z && b.hi.x <= hi.x && b.hi.y <= hi.y &&
           b.hi.z <= hi.z;
  }
};

// A per-corner attribute of the surface (texture coordinates, face tags,
// user values) that fablets read as varyings: `components` 32-bit words per
// triangle corner, 3 corners per triangle in triangle order. Words hold
// floats as IEEE bits or ints as is, the layout of OpenFL's kernel records
// (core/openfl/kernel_abi.h), so they are copied into records unchanged.
// Storing corners, not vertices, keeps texture seams sharp.
struct CornerAttribute {
  std::string name;
  int components = 1;    // 1..4
  bool integer = false;  // int words, else float bits
  std::vector<std::uint32_t> words;

  const std::uint32_t* corner(std::size_t triangle, int corner) const {
    return words.data() + (triangle * 3 + std::size_t(corner)) * std::size_t(components);
  }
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
  // Surface attributes; "uv" (float2) comes from the file's texture
  // coordinates, others from the fab world's shape attribute rules.
  std::vector<CornerAttribute> attributes;

  const CornerAttribute* findAttribute(const std::string& name) const;

  Box3 bounds() const;
  // Volume enclosed by a closed, consistently oriented mesh (divergence
  // theorem); the absolute value is returned so orientation does not matter.
  double enclosedVolume() const;
};

}  // namespace openfab::geometry
