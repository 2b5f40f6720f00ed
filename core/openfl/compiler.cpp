#include "core/openfl/compiler.h"

#include "core/common/checksum.h"
#include "core/openfl/interval_emitter.h"
#include "core/openfl/kernel_emitter.h"
#include "core/openfl/lexer.h"
#include "core/openfl/parser.h"
#include "core/openfl/reflection.h"
#include "core/openfl/sema.h"
#include "core/openfl/spirv_compiler.h"
#include "core/openfl/stdlib_catalog.h"

namespace openfab::openfl {
namespace {

// Bumped whenever generated code or reflection changes, so stale cache
// entries miss.
constexpr std::string_view kCompilerVersion = "openfl-7";

std::uint32_t crcOf(std::string_view text) {
  return crc32Of({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

std::filesystem::path shaderDirOf(const CompileOptions& options) {
  return options.shaderDir.empty() ? defaultShaderDir() : options.shaderDir;
}

std::string hashWith(std::string_view source, const CompileOptions& options) {
  std::string settings = std::string(kCompilerVersion) + "|loop=" + std::to_string(options.loopLimit) +
                         "|stdlib=" + crc32Hex(stdlibFingerprint(shaderDirOf(options)));
  return crc32Hex(crcOf(source)) + crc32Hex(crcOf(settings));
}

CompiledModule build(const std::string& glsl, const std::string& name, const CompileOptions& options,
                     Diagnostics& diagnostics) {
  CompiledModule module{glsl, {}};
  if (options.generateSpirv) module.spirv = compileKernel(glsl, name, shaderDirOf(options), diagnostics);
  return module;
}

}  // namespace

std::string fabletContentHash(std::string_view source, const CompileOptions& options) {
  return hashWith(source, options);
}

CompiledFablet compileFablet(std::string_view source, const std::string& path, const CompileOptions& options) {
  SourceFile file(path, std::string(source));
  Diagnostics diagnostics(file);
  StdlibCatalog stdlib = StdlibCatalog::cached(shaderDirOf(options));
  std::vector<Token> tokens = tokenize(file, diagnostics);
  std::unique_ptr<FabletDecl> fablet = parseFablet(tokens, diagnostics);
  // Analysis of a tree with syntax errors would mostly report their echoes.
  if (!fablet || diagnostics.hasErrors()) {
    diagnostics.throwIfErrors();
  }
  analyze(*fablet, stdlib, diagnostics);
  diagnostics.throwIfErrors();

  CompiledFablet compiled;
  compiled.name = fablet->name;
  compiled.contentHash = hashWith(source, options);
  KernelOptions kernel{options.loopLimit};
  if (fablet->surface.present)
    compiled.surface = build(emitSurfaceKernel(*fablet, kernel), fablet->name + ".surface", options, diagnostics);
  IntervalKernel interval;
  if (fablet->surface.present) {
    interval = emitIntervalSurfaceKernel(*fablet, kernel);
    if (interval.glsl) compiled.intervalSurface = build(*interval.glsl, fablet->name + ".interval_surface", options, diagnostics);
  }
  if (fablet->volume.present)
    compiled.volume = build(emitVolumeKernel(*fablet, kernel), fablet->name + ".volume", options, diagnostics);
  diagnostics.throwIfErrors();
  compiled.reflection = reflect(*fablet, options, compiled, interval.unavailableReason);
  compiled.reflection["source"] = path;
  return compiled;
}

}  // namespace openfab::openfl
