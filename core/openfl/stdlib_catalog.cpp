#include "core/openfl/stdlib_catalog.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "core/common/checksum.h"
#include "core/openfl/glslang_includer.h"
#include "core/openfl/glslang_process.h"

namespace openfab::openfl {
namespace {

constexpr std::string_view kPublicPrefix = "ofl_";

// Comments and preprocessor lines removed, so only declarations remain.
std::string stripped(std::string_view glsl) {
  std::string out;
  bool lineStart = true;
  for (std::size_t i = 0; i < glsl.size(); ++i) {
    if (glsl.compare(i, 2, "//") == 0 || (lineStart && glsl[i] == '#')) {
      while (i < glsl.size() && glsl[i] != '\n') ++i;
    } else if (glsl.compare(i, 2, "/*") == 0) {
      std::size_t end = glsl.find("*/", i + 2);
      i = end == std::string_view::npos ? glsl.size() : end + 1;
      continue;
    }
    if (i >= glsl.size()) break;
    out += glsl[i];
    if (glsl[i] == '\n') lineStart = true;
    else if (glsl[i] != ' ' && glsl[i] != '\t') lineStart = false;
  }
  return out;
}

std::optional<Type> parameterType(const std::string& declaration) {
  static const std::regex kParam(R"(^\s*(?:const\s+)?(?:in\s+)?(\w+)\s+\w+\s*$)");
  std::smatch m;
  if (!std::regex_match(declaration, m, kParam)) return std::nullopt;  // out/inout, arrays
  return builtinTypeNamed(m[1].str());
}

}  // namespace

void StdlibCatalog::addSource(std::string_view glsl) {
  std::string text = stripped(glsl);
  static const std::regex kHeader(R"((\w+)\s+(\w+)\s*\(([^()]*)\)\s*$)");
  int depth = 0;
  std::size_t statementStart = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '{') {
      if (depth++ == 0) {
        std::string header = text.substr(statementStart, i - statementStart);
        std::smatch m;
        if (std::regex_search(header, m, kHeader) && m[2].str().rfind(kPublicPrefix, 0) == 0) {
          std::optional<Type> result = m[1] == "void" ? std::optional(Type::voidType()) : builtinTypeNamed(m[1].str());
          StdlibFunction fn{m[2].str().substr(kPublicPrefix.size()), m[2].str(), result.value_or(Type::error()), {}};
          bool usable = result.has_value() && !result->isHandle();
          std::string params = m[3].str();
          std::stringstream list(params);
          std::string one;
          while (usable && std::getline(list, one, ',')) {
            std::optional<Type> t = parameterType(one);
            usable = t.has_value() && !t->isHandle() && !t->isVoid();
            if (usable) fn.parameters.push_back(*t);
          }
          if (usable) functions_.push_back(std::move(fn));
        }
      }
    } else if (c == '}') {
      if (depth > 0 && --depth == 0) statementStart = i + 1;
    } else if (c == ';' && depth == 0) {
      statementStart = i + 1;
    }
  }
}

StdlibCatalog StdlibCatalog::scan(const std::filesystem::path& shaderDir) {
  ensureGlslangInitialized();
  static const char* const kProbe =
      "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"openfl/stdlib.glsl\"\n";
  glslang::TShader shader(EShLangCompute);
  shader.setStrings(&kProbe, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  GlslangIncluder includer(shaderDir);
  std::string preprocessed;
  StdlibCatalog catalog;
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.preprocess(GetDefaultResources(), 450, ENoProfile, false, false, messages, &preprocessed, includer))
    return catalog;
  catalog.addSource(preprocessed);
  return catalog;
}

StdlibCatalog StdlibCatalog::cached(const std::filesystem::path& shaderDir) {
  std::string stamp;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(shaderDir / "openfl", ec)) {
    auto time = std::filesystem::last_write_time(entry.path(), ec).time_since_epoch().count();
    stamp += entry.path().filename().string() + ':' + std::to_string(entry.file_size(ec)) + ':' + std::to_string(time) + ';';
  }
  static std::mutex mutex;
  static std::map<std::string, std::pair<std::string, StdlibCatalog>> catalogs;  // folder -> (stamp, catalog)
  std::lock_guard lock(mutex);
  auto& slot = catalogs[shaderDir.string()];
  if (slot.first != stamp || stamp.empty()) slot = {stamp, scan(shaderDir)};
  return slot.second;
}

std::vector<const StdlibFunction*> StdlibCatalog::named(std::string_view name) const {
  std::vector<const StdlibFunction*> found;
  for (const StdlibFunction& fn : functions_)
    if (fn.name == name) found.push_back(&fn);
  return found;
}

std::uint32_t stdlibFingerprint(const std::filesystem::path& shaderDir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(shaderDir / "openfl", ec))
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::string all;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    all += file.filename().string() + '\0';
    all.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    all += '\0';
  }
  return crc32Of({reinterpret_cast<const std::uint8_t*>(all.data()), all.size()});
}

}  // namespace openfab::openfl
