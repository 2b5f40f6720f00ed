#pragma once
// The OpenFL compiler's entry point: source text in, SPIR-V kernels and
// reflection out. This is the static half of the thesis' staged
// compilation (chapter 5); fablet_cache stores the result on disk and the
// runtime binds uniforms to it without recompiling.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/openfl/kernel_abi.h"

namespace openfab::openfl {

struct CompileOptions {
  std::uint32_t loopLimit = abi::kDefaultLoopLimit;  // default loop budget per invocation
  std::filesystem::path shaderDir;                   // empty: defaultShaderDir()
  bool generateSpirv = true;                         // false: stop after GLSL (fuzzing, --emit glsl)
};

struct CompiledModule {
  std::string glsl;
  std::vector<std::uint32_t> spirv;  // empty when generateSpirv is false
};

struct CompiledFablet {
  std::string name;
  std::string contentHash;  // 16 hex digits: source, options, standard library
  std::optional<CompiledModule> surface;
  std::optional<CompiledModule> volume;
  std::optional<CompiledModule> intervalSurface;
  nlohmann::json reflection;
};

// Throws CompileError (an InputError) listing every problem in the fablet.
CompiledFablet compileFablet(std::string_view source, const std::string& path, const CompileOptions& options = {});

// The cache key compileFablet would give, without compiling.
std::string fabletContentHash(std::string_view source, const CompileOptions& options);

}  // namespace openfab::openfl
