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

  // The records of the points at `weights` of triangle t's corners, one
  // after another from `records` (weights outside [0, 1] extrapolate, for
  // the helper lanes of a derivative quad). Floats interpolate; integers,
  // which cannot, take the corner `integerCorner`. The points of one
  // triangle go together because what the triangle gives all of them (its
  // corners, normals and uvs, dP/du and dP/dv) is then looked up once: as
  // quads, the surface phase writes four records a point (the records
  // were 18 % of the MagicPostcard's time, then 13 %).
  void write(std::uint32_t t, std::span<const glm::dvec3> weights, int integerCorner, std::uint32_t* records) const;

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
