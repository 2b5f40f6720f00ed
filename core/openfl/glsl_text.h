#pragma once
// Generated GLSL with `#line` bookkeeping. Code that comes from the .ofl
// file is preceded by `#line L 1` (source string 1 = the fablet), so any
// message glslang gives points at the fablet line; generated code is
// marked as source string 0 so its messages are recognisably ours.
#include <cstdint>
#include <string>

namespace openfab::openfl {

inline constexpr int kFabletSourceString = 1;
inline constexpr int kGeneratedSourceString = 0;

class GlslText {
 public:
  // Appends text; it may span several lines.
  void append(const std::string& text);
  // The next line written is line `oflLine` of the fablet.
  void mapToFablet(std::uint32_t oflLine);
  // Back to generated code, numbered by its position in the output.
  void mapToGenerated();
  // The same after `#include`s, which restart glslang's line numbering.
  void resumeAfterIncludes();
  const std::string& text() const { return text_; }

 private:
  void directive(const std::string& line);
  std::string text_;
  std::uint32_t outputLine_ = 1;   // line number in text_ of the next line
  bool inFablet_ = false;
  std::uint32_t fabletLine_ = 0;   // fablet line of the next line, when inFablet_
};

}  // namespace openfab::openfl
