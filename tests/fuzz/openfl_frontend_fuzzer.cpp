// libFuzzer target: any byte string through the OpenFL front end (lexer,
// parser, semantic analysis) and GLSL generation. The only acceptable
// outcomes are a compiled fablet or a CompileError; any other exception,
// crash, sanitizer report or hang is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/openfl/compiler.h"
#include "core/openfl/diagnostics.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  openfab::openfl::CompileOptions options;
  options.generateSpirv = false;  // glslang is not ours to fuzz; keep runs fast
  std::string_view source(reinterpret_cast<const char*>(data), size);
  try {
    openfab::openfl::compileFablet(source, "fuzz.ofl", options);
  } catch (const openfab::openfl::CompileError& e) {
    if (e.diagnostics().empty()) __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
