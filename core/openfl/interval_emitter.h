#pragma once
// The interval variant of the @Surface phase: the same program with every
// number replaced by an interval, so that one invocation bounds the
// displacement over a whole patch of surface (thesis §5, §6.1 Bounds).
//
// Conditions become three-valued. When one may go either way both branches
// run with `oflk_maybe` set, in which assignments widen (hull) instead of
// overwrite and returns accumulate, so every variable always contains all
// values any path could give it. Texture samples are bounded by [0, 1]
// (texels are unorm). Constructs with no sound interval form here (bit
// operations, integer division, stdlib noise, matrices, structs, break
// under an uncertain condition, ...) make the variant unavailable, with the
// reason recorded in reflection; the engine then uses its fallback bound.
#include <optional>
#include <string>

#include "core/openfl/ast.h"
#include "core/openfl/kernel_emitter.h"

namespace openfab::openfl {

struct IntervalKernel {
  std::optional<std::string> glsl;  // null when unavailable
  std::string unavailableReason;    // "integer division at 12:7", when unavailable
};

IntervalKernel emitIntervalSurfaceKernel(const FabletDecl& fablet, const KernelOptions& options);

}  // namespace openfab::openfl
