#pragma once
// The input records of a fablet's @Surface kernel (docs/openfl.md §6):
// position, normal, uv, dP/du, dP/dv, then the mesh attributes the fablet
// declares, for a point of an object's base surface. The tessellator's
// micro vertices, the nearest-attribute corners and the interval bounds all
// feed the kernel through here.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/geometry/triangle_mesh.h"
#include "core/openfl/compiler.h"
#include "core/tessellate/surface_frames.h"

namespace openfab::fablet {

class SurfaceRecords {
 public:
  // Errors (a mesh attribute the shape lacks or has with another type)
  // name `where`.
  SurfaceRecords(const openfl::CompiledFablet& fablet, const tessellate::SurfaceFrames& frames,
                 const std::string& where);

  std::uint32_t stride() const { return stride_; }

  // What base triangle t gives every point of it: its corners, their
  // normals and uvs, dP/du and dP/dv. Looked up once for the points of one
  // triangle: the surface phase's points come a patch at a time, nearly all
  // of one triangle, and looked up per point it was most of the records'
  // time (6 % of the 3-inch Spikes' instructions in slices 200-260).
  struct Triangle {
    std::uint32_t t = ~0u;
    glm::dvec3 corner[3];
    glm::vec3 normal[3];
    glm::vec2 uv[3] = {};
    glm::vec3 dPdu{0.0f}, dPdv{0.0f};
  };
  Triangle triangle(std::uint32_t t) const;

  // The record of the point at `weights` of the triangle's corners (weights
  // outside [0, 1] extrapolate, for the helper lanes of a derivative quad).
  // Floats interpolate; integers, which cannot, take the corner
  // `integerCorner`.
  void write(const Triangle& triangle, const glm::dvec3& weights, int integerCorner, std::uint32_t* record) const;

  // The interval kernel's input for the whole of triangle t: the lowest and
  // the highest value each field takes over it.
  void writeBounds(std::uint32_t t, std::uint32_t* lo, std::uint32_t* hi) const;

 private:
  struct Attribute {
    const geometry::CornerAttribute* values;
    std::uint32_t offsetWords;
  };
  const tessellate::SurfaceFrames& frames_;
  const geometry::CornerAttribute* uv_ = nullptr;
  std::vector<Attribute> attributes_;
  std::uint32_t stride_ = 0;
};

// The mesh attribute `name` as a fablet declares it (`type`); errors name
// `where` and say what is missing.
const geometry::CornerAttribute& meshAttribute(const geometry::TriangleMesh& mesh, const std::string& name,
                                               const std::string& type, const std::string& where);

// Words and kind of an OpenFL varying type ("float2", "int", "bool").
struct VaryingType {
  int components = 1;
  bool integer = false;
};
VaryingType varyingType(const std::string& type);

}  // namespace openfab::fablet
