#pragma once
// Compile errors of one fablet. The compiler keeps going after an error so
// that one run reports several problems; each names the file, line and
// column and quotes the line with a caret under the offending text.
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/openfl/source_file.h"

namespace openfab::openfl {

struct Diagnostic {
  SourceRange range;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(const SourceFile& source) : source_(source) {}

  // Too many errors usually means one root cause cascading; later ones are
  // dropped so the first screenful stays readable.
  static constexpr std::size_t kMaxErrors = 50;

  void error(SourceRange range, std::string message);
  bool hasErrors() const { return !errors_.empty(); }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  const SourceFile& source() const { return source_; }

  // "file:line:col: error: message", the source line and a caret line.
  std::string format(const Diagnostic& diagnostic) const;
  std::string formatAll() const;
  // Throws CompileError when any error was reported.
  void throwIfErrors() const;

 private:
  const SourceFile& source_;
  std::vector<Diagnostic> errors_;
  bool truncated_ = false;
};

// All errors of a failed compile. `where()` is the first error's location,
// `what()` the full formatted report.
class CompileError : public InputError {
 public:
  CompileError(std::string where, std::string report, std::vector<Diagnostic> diagnostics)
      : InputError(std::move(where), std::move(report)), diagnostics_(std::move(diagnostics)) {}
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace openfab::openfl
