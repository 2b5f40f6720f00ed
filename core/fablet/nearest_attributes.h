#pragma once
// The values the volume phase's @nearest varyings read at the nearest
// surface point (docs/openfl.md §3, "Matching surface outputs to volume
// inputs"): a surface output of the fablet's @Surface, or a mesh attribute.
//
// Surface outputs come from running the @Surface kernel on every triangle
// corner, with the triangle as a 2x2 quad (its three corners plus the
// fourth corner of the parallelogram they span), so texture filter widths
// follow the triangle's size. They are read on the base (undisplaced)
// surface; docs/fablet-runtime.md says why.
//
// Values are kept per corner and interpolated at the nearest point with its
// barycentric weights; integer varyings (face tags) take the value of the
// corner with the largest weight, since a tag cannot be averaged.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/fablet/kernel.h"
#include "core/fablet/nearest_surface.h"
#include "core/fablet/surface_records.h"
#include "core/tessellate/surface_frames.h"

namespace openfab::fablet {

class NearestAttributes {
 public:
  // `surface` is the @Surface kernel when the fablet has one. Errors name
  // `where` (the object).
  NearestAttributes(const openfl::CompiledFablet& fablet, const tessellate::SurfaceFrames& frames, Kernel* surface,
                    const std::string& where);

  // Writes every @nearest varying of one voxel's nearest record.
  void write(const NearestPoint& hit, std::uint32_t* record) const;

 private:
  struct Varying {
    std::uint32_t offsetWords = 0;
    int components = 1;
    bool integer = false;
    std::vector<std::uint32_t> corners;  // components words per corner
  };
  std::vector<Varying> varyings_;
};

}  // namespace openfab::fablet
