#pragma once
// The values the volume phase's @nearest varyings read at the nearest
// surface point (docs/openfl.md §3, "Matching surface outputs to volume
// inputs"): a surface output of the fablet's @Surface, or a mesh attribute.
//
// A hit names a point of the base surface: its triangle and barycentric
// weights (for a displaced surface, the base point under the nearest
// displaced point). Mesh attributes are linear over a base triangle, so
// they are kept per corner and interpolated with the weights; integer
// varyings (face tags) take the corner with the largest weight, since a tag
// cannot be averaged.
//
// Surface outputs are not linear: a texture read or a procedural pattern
// varies within a base triangle. They come from running @Surface at the
// hit's base point itself, as the surface phase runs it on a micro vertex
// (fablet_surface_phase.h: same quad, same filter widths), so a hit on a
// micro vertex reads exactly what that vertex computed. An output that
// only copies a mesh attribute (openfl/surface_copies.h) is bound to that
// attribute by the compiler and read here as one: the same arithmetic as
// SurfaceRecords::write, so the same bits, without running @Surface.
#include <cstdint>
#include <string>
#include <vector>

#include "core/fablet/nearest_surface.h"
#include "core/openfl/compiler.h"
#include "core/tessellate/surface_frames.h"

namespace openfab::fablet {

class NearestAttributes {
 public:
  // Errors (a mesh attribute the shape lacks) name `where` (the object).
  NearestAttributes(const openfl::CompiledFablet& fablet, const tessellate::SurfaceFrames& frames,
                    const std::string& where);

  // Writes the mesh-attribute varyings of one voxel's nearest record.
  void writeMeshAttributes(const NearestPoint& hit, std::uint32_t* record) const;

  // Whether a varying reads a surface output; then the caller runs
  // @Surface at the hit's base point and passes its output record here.
  bool readsSurfaceOutputs() const { return !fromSurface_.empty(); }
  void writeSurfaceOutputs(const std::uint32_t* output, std::uint32_t* record) const;

 private:
  struct MeshVarying {
    std::uint32_t offsetWords = 0;
    int components = 1;
    bool integer = false;
    std::vector<std::uint32_t> corners;  // components words per corner
  };
  struct SurfaceVarying {
    std::uint32_t offsetWords = 0;  // in the nearest record
    std::uint32_t outputWords = 0;  // in @Surface's output record
    int components = 1;
  };
  std::vector<MeshVarying> fromMesh_;
  std::vector<SurfaceVarying> fromSurface_;
};

}  // namespace openfab::fablet
