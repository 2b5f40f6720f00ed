#pragma once
// GLSL -> SPIR-V in process with glslang, then spirv-val (SPIRV-Tools) on
// every module. glslang messages on fablet lines (source string 1, see
// glsl_text.h) become OpenFL diagnostics; anything else is a compiler bug.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/openfl/diagnostics.h"

namespace openfab::openfl {

// The standard library folder: $OPENFAB_SHADER_DIR when set, else the
// repository's shaders/ folder.
std::filesystem::path defaultShaderDir();

// Compiles one compute kernel for Vulkan 1.3 (SPIR-V 1.6). `#include`
// resolves inside `shaderDir` only. Errors attributable to the fablet go to
// `diagnostics` (and the result is empty); others throw std::logic_error
// quoting the generated GLSL line, since they mean the generator is wrong.
std::vector<std::uint32_t> compileKernel(const std::string& glsl, const std::string& moduleName,
                                         const std::filesystem::path& shaderDir, Diagnostics& diagnostics);

// spirv-val for Vulkan 1.3; returns the validator's messages, empty if valid.
std::string validateSpirv(const std::vector<std::uint32_t>& words);

}  // namespace openfab::openfl
