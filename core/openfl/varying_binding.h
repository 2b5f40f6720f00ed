#pragma once
// How @Volume's @nearest varyings are fed. A volume varying `x` reads, at
// the nearest surface point:
//   1. the surface output `out T xOut`, if the @Surface phase has one;
//   2. else the surface output `out T x`;
//   3. else the mesh attribute `x` itself (undisplaced, interpolated).
// Rule 1 is what makes the thesis' MagicPostcard work (`uvOut` -> `uv`).
// An output that is a plain copy of a @Surface input (surface_copies.h)
// binds to that input's mesh attribute instead: the same value at the
// nearest point, read without running @Surface there.
#include <string>
#include <vector>

#include "core/openfl/ast.h"
#include "core/openfl/diagnostics.h"

namespace openfab::openfl {

struct VolumeVaryingBinding {
  const Param* varying;          // the @Volume varying
  bool fromSurfaceOutput;        // rule 1 or 2; false: mesh attribute
  std::string sourceName;        // `xOut`, `x`, or the mesh attribute `x`
  std::string copiedOutput;      // the surface output that copies mesh attribute `sourceName`, if any
};

std::vector<VolumeVaryingBinding> bindVolumeVaryings(const FabletDecl& fablet);
// Reports type mismatches between a volume varying and what feeds it.
void checkVaryingBindings(const FabletDecl& fablet, Diagnostics& diagnostics);

}  // namespace openfab::openfl
