#pragma once
// glslang include handler for `#include "x"` (GL_GOOGLE_include_directive):
// paths resolve against the including file's folder, then the root, and
// may not leave the root, so a fablet's kernels see exactly the standard
// library they were compiled with.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <glslang/Public/ShaderLang.h>

namespace openfab::openfl {

class GlslangIncluder : public glslang::TShader::Includer {
 public:
  explicit GlslangIncluder(std::filesystem::path root);
  IncludeResult* includeLocal(const char* headerName, const char* includerName, size_t depth) override;
  IncludeResult* includeSystem(const char* headerName, const char* includerName, size_t depth) override;
  void releaseInclude(IncludeResult* result) override;

 private:
  IncludeResult* open(const std::filesystem::path& path);
  std::filesystem::path root_;
  std::map<IncludeResult*, std::unique_ptr<std::string>> contents_;
};

}  // namespace openfab::openfl
