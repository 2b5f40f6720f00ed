#pragma once
// How the fablet editor compiles: text in, diagnostics and (when there are
// none) a build out. Compiles run on a worker thread, so implementations
// must be safe to call from any thread and keep no state between calls.
#include <memory>
#include <string>
#include <vector>

#include "ui/editor/editor_diagnostic.h"

namespace openfab::openfl {
struct CompiledFablet;
}

namespace openfab::ui {

// A successful compile: the source it came from and its kernels (GLSL,
// SPIR-V, reflection) for the fablet runtime.
struct FabletBuild {
  std::string path;
  std::string source;
  std::shared_ptr<const openfl::CompiledFablet> compiled;
};

struct CompileOutcome {
  std::vector<EditorDiagnostic> diagnostics;
  std::shared_ptr<const FabletBuild> build;  // null when there were errors
};

class FabletCompiler {
 public:
  virtual ~FabletCompiler() = default;
  virtual CompileOutcome compile(const std::string& path, const std::string& source) const = 0;
};

// The OpenFL compiler (core/openfl/compiler.h): front end, GLSL kernels and
// SPIR-V, every problem reported with its line and column.
class OpenflCompiler final : public FabletCompiler {
 public:
  CompileOutcome compile(const std::string& path, const std::string& source) const override;
};

}  // namespace openfab::ui
