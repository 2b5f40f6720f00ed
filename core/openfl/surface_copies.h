#pragma once
// Which @Surface outputs are plain copies of a @Surface input varying, as
// MagicPostcard's `uvOut = uv;` and `faceOut = face;`.
//
// A @nearest volume varying fed by such an output reads, at the nearest
// point, the input's mesh attribute at the hit's base point: exactly what
// @Surface would have copied there. Knowing that lets the engine read the
// mesh attribute instead of running @Surface (as a derivative quad, when it
// samples textures) at every voxel's nearest point.
#include <optional>
#include <string>

#include "core/openfl/ast.h"

namespace openfab::openfl {

// The input varying that output `output` copies, when the body's first
// statements, before any can return, include `output = input;` with both
// names the phase's varyings of one type, the statements before it do not
// mention `input`, and no other statement mentions `output`. Otherwise
// none: the output may be computed, conditional, or written again.
std::optional<std::string> copiedInput(const PhaseDecl& surface, const std::string& output);

}  // namespace openfab::openfl
