#pragma once
// Reflection JSON of a compiled fablet: everything the engine needs to
// bind and run the kernels without reading OpenFL: uniforms with std140
// offsets, materials, textures, varyings and record layouts, bindings,
// whether distance() or @nearest varyings are used, and how far from the
// surface distance() matters (distance_band.h).
#include <nlohmann/json.hpp>

#include "core/openfl/ast.h"
#include "core/openfl/compiler.h"

namespace openfab::openfl {

// `intervalUnavailable` says why there is no interval surface kernel.
nlohmann::json reflect(const FabletDecl& fablet, const CompileOptions& options, const CompiledFablet& compiled,
                       const std::string& intervalUnavailable);

}  // namespace openfab::openfl
