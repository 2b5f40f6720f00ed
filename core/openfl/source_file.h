#pragma once
// An OpenFL source text with its path, and positions inside it. Diagnostics
// quote the offending line, so the text keeps an index of line starts.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace openfab::openfl {

// 1-based line and column (columns count bytes, as editors do for ASCII).
struct SourceLocation {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
};

// A half-open byte range in the source; `begin` is where a caret points.
struct SourceRange {
  SourceLocation begin;
  std::uint32_t length = 1;
};

class SourceFile {
 public:
  SourceFile(std::string path, std::string text);

  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  // The text of a 1-based line without its newline; empty past the end.
  std::string_view lineText(std::uint32_t line) const;
  SourceLocation locationOf(std::size_t offset) const;

 private:
  std::string path_;
  std::string text_;
  std::vector<std::size_t> lineStarts_;
};

}  // namespace openfab::openfl
