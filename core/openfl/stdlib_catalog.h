#pragma once
// The standard library functions a fablet may call, read from the GLSL
// itself (shaders/openfl/stdlib.glsl, preprocessed by glslang so macro-made
// functions count) so the compiler and the library can never disagree. A GLSL function `ofl_fbm` is OpenFL's `fbm`;
// functions whose types OpenFL has no name for (library structs, arrays,
// out parameters) are internal to the library and not offered.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/openfl/types.h"

namespace openfab::openfl {

struct StdlibFunction {
  std::string name;  // OpenFL name
  std::string glsl;  // GLSL name
  Type result;
  std::vector<Type> parameters;
};

class StdlibCatalog {
 public:
  // Preprocesses `shaderDir`/openfl/stdlib.glsl. A missing library gives
  // an empty catalog; the kernel compile then reports the missing include.
  static StdlibCatalog scan(const std::filesystem::path& shaderDir);
  // scan() once per process and shader folder, again only when a file in
  // its openfl/ folder changed (name, size or time): compiles stay fast.
  static StdlibCatalog cached(const std::filesystem::path& shaderDir);
  // Adds the public functions defined in preprocessed GLSL text.
  void addSource(std::string_view glsl);

  std::vector<const StdlibFunction*> named(std::string_view name) const;

 private:
  std::vector<StdlibFunction> functions_;
};

// CRC-32 of the library's files (`shaderDir`/openfl/*, names and bytes in
// name order), part of the fablet cache key. Read straight from the files,
// not from a scan: glslang builds its built-in symbol tables even to
// preprocess, a third of a second on one core that a cache hit (a repeated
// `openfab render`) would otherwise spend before its first slice.
std::uint32_t stdlibFingerprint(const std::filesystem::path& shaderDir);

}  // namespace openfab::openfl
