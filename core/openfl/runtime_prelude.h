#pragma once
// GLSL that every generated kernel carries besides the standard library
// (shaders/openfl): the loop budget, the attribute structs, the status
// report and texture sampling. The kernels' own
// entry points are written by kernel_emitter.
#include <cstdint>
#include <string>

#include "core/openfl/ast.h"

namespace openfab::openfl {

// Loop budget (a specialization constant with `defaultLoopLimit`),
// attribute structs and the status report (storage buffer at
// `statusBinding`). Names start with oflk_/Oflk, apart from the standard
// library's ofl_ and the fablet's own u_/f_/m_ names.
std::string runtimePrelude(unsigned defaultLoopLimit, std::uint32_t statusBinding);
// MaterialComposition specialised to the fablet: materials reach a fablet
// only as its K Material uniforms, so a composition is K amounts indexed by
// uniform, and every method is straight-line code over constant indices
// (no searching, no dynamically indexed private arrays). Uniforms bound to
// the same printer material share the first one's entry. Needs the uniform
// block declared before it.
std::string compositionPrelude(const FabletDecl& fablet);
// Texture sampling. The surface phase runs vertices in 2x2 quads and takes
// filter footprints from the quad neighbours, like fragment shaders; the
// volume phase has no neighbours and samples an explicit mip level.
std::string samplingPrelude(bool surfacePhase, bool textures2D, bool textures3D);

}  // namespace openfab::openfl
