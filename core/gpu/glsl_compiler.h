#pragma once
// Minimal in-process GLSL -> SPIR-V compilation of compute shaders with
// glslang, for the runtime's own kernels, tests and benchmarks. (The OpenFL
// compiler in core/openfl has its own, richer driver.)
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace openfab::gpu {

// Compiles a GLSL 4.50 compute shader for Vulkan 1.3 / SPIR-V 1.6.
// `#include "x"` (GL_GOOGLE_include_directive) resolves against the
// including file's folder, then against `includeDir` (normally the repo's
// shaders/ folder). Throws ShaderBuildError carrying glslang's log.
// Thread-safe.
std::vector<std::uint32_t> compileGlslCompute(std::string_view source, const std::filesystem::path& includeDir,
                                              std::string_view sourceName = "kernel.comp");

// The repo's shaders/ folder, where the OpenFL standard library lives.
std::filesystem::path standardShaderDir();

}  // namespace openfab::gpu
