#include "core/openfl/glslang_includer.h"

#include <fstream>
#include <sstream>

namespace openfab::openfl {
namespace {

bool isInside(const std::filesystem::path& path, const std::filesystem::path& root) {
  auto rel = path.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

GlslangIncluder::GlslangIncluder(std::filesystem::path root)
    : root_(std::filesystem::weakly_canonical(std::move(root))) {}

glslang::TShader::Includer::IncludeResult* GlslangIncluder::includeLocal(const char* headerName,
                                                                          const char* includerName, size_t) {
  std::filesystem::path includer(includerName ? includerName : "");
  if (includer.is_absolute()) {
    auto candidate = std::filesystem::weakly_canonical(includer.parent_path() / headerName);
    if (isInside(candidate, root_) && std::filesystem::is_regular_file(candidate)) return open(candidate);
  }
  return includeSystem(headerName, includerName, 0);
}

glslang::TShader::Includer::IncludeResult* GlslangIncluder::includeSystem(const char* headerName, const char*, size_t) {
  auto candidate = std::filesystem::weakly_canonical(root_ / headerName);
  if (!isInside(candidate, root_) || !std::filesystem::is_regular_file(candidate)) return nullptr;
  return open(candidate);
}

glslang::TShader::Includer::IncludeResult* GlslangIncluder::open(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return nullptr;
  std::ostringstream text;
  text << in.rdbuf();
  auto content = std::make_unique<std::string>(text.str());
  auto* result = new IncludeResult(path.string(), content->data(), content->size(), nullptr);
  contents_.emplace(result, std::move(content));
  return result;
}

void GlslangIncluder::releaseInclude(IncludeResult* result) {
  contents_.erase(result);
  delete result;
}

}  // namespace openfab::openfl
