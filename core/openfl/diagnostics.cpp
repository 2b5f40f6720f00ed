#include "core/openfl/diagnostics.h"

#include <algorithm>

namespace openfab::openfl {

void Diagnostics::error(SourceRange range, std::string message) {
  if (errors_.size() >= kMaxErrors) {
    truncated_ = true;
    return;
  }
  errors_.push_back({range, std::move(message)});
}

std::string Diagnostics::format(const Diagnostic& d) const {
  const SourceLocation& at = d.range.begin;
  std::string out = source_.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                    ": error: " + d.message + "\n";
  std::string_view line = source_.lineText(at.line);
  out.append(line);
  out += "\n";
  // Tabs are kept in the caret line so the caret lines up in any editor.
  std::size_t caretColumn = std::min<std::size_t>(at.column - 1, line.size());
  for (std::size_t i = 0; i < caretColumn; ++i) out += line[i] == '\t' ? '\t' : ' ';
  out += '^';
  std::size_t tilde = std::min<std::size_t>(d.range.length, line.size() - caretColumn + 1);
  for (std::size_t i = 1; i < tilde; ++i) out += '~';
  out += "\n";
  return out;
}

std::string Diagnostics::formatAll() const {
  std::string out;
  for (const Diagnostic& d : errors_) out += format(d);
  if (truncated_) out += "too many errors; stopped after " + std::to_string(kMaxErrors) + "\n";
  return out;
}

void Diagnostics::throwIfErrors() const {
  if (errors_.empty()) return;
  const SourceLocation& at = errors_.front().range.begin;
  std::string where = source_.path() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  std::string report = formatAll();
  if (!report.empty() && report.back() == '\n') report.pop_back();
  // InputError prefixes `where`, so the report starts after the location.
  std::string body = report.substr(std::min(report.size(), where.size() + 2));
  throw CompileError(std::move(where), std::move(body), errors_);
}

}  // namespace openfab::openfl
