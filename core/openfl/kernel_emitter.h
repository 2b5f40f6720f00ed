#pragma once
// Complete GLSL 4.50 compute kernels for the two phases of an analyzed
// fablet, following the ABI in kernel_abi.h.
#include <cstdint>
#include <string>

#include "core/openfl/ast.h"

namespace openfab::openfl {

struct KernelOptions {
  std::uint32_t loopLimit;  // default of the loop-budget specialization constant
};

std::string emitSurfaceKernel(const FabletDecl& fablet, const KernelOptions& options);
std::string emitVolumeKernel(const FabletDecl& fablet, const KernelOptions& options);

}  // namespace openfab::openfl
