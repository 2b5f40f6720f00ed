#include "ui/editor/fablet_compiler.h"

#include "core/openfl/compiler.h"
#include "core/openfl/diagnostics.h"

namespace openfab::ui {

CompileOutcome OpenflCompiler::compile(const std::string& path, const std::string& source) const {
  CompileOutcome outcome;
  try {
    auto compiled = std::make_shared<const openfl::CompiledFablet>(openfl::compileFablet(source, path));
    outcome.build = std::make_shared<const FabletBuild>(FabletBuild{path, source, std::move(compiled)});
  } catch (const openfl::CompileError& error) {
    for (const openfl::Diagnostic& d : error.diagnostics())
      outcome.diagnostics.push_back({int(d.range.begin.line), int(d.range.begin.column), int(d.range.length),
                                     QString::fromStdString(d.message)});
  } catch (const InputError& error) {
    // Problems outside the text (a missing standard library) have no
    // place in the source; they are shown on the first line.
    outcome.diagnostics.push_back({1, 1, 1, QString::fromStdString(error.what())});
  }
  return outcome;
}

}  // namespace openfab::ui
