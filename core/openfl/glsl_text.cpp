#include "core/openfl/glsl_text.h"

#include <algorithm>

namespace openfab::openfl {

void GlslText::append(const std::string& text) {
  text_ += text;
  auto newlines = static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n'));
  outputLine_ += newlines;
  fabletLine_ += newlines;
}

void GlslText::directive(const std::string& line) {
  if (!text_.empty() && text_.back() != '\n') append("\n");
  text_ += line + "\n";
  ++outputLine_;
}

void GlslText::mapToFablet(std::uint32_t oflLine) {
  if (inFablet_ && fabletLine_ == oflLine && (text_.empty() || text_.back() == '\n')) return;
  directive("#line " + std::to_string(oflLine) + " " + std::to_string(kFabletSourceString));
  inFablet_ = true;
  fabletLine_ = oflLine;
}

void GlslText::resumeAfterIncludes() {
  inFablet_ = true;
  mapToGenerated();
}

void GlslText::mapToGenerated() {
  if (!inFablet_) return;
  // After this directive the next line is numbered by its real position.
  directive("#line " + std::to_string(outputLine_ + 1) + " " + std::to_string(kGeneratedSourceString));
  inFablet_ = false;
}

}  // namespace openfab::openfl
