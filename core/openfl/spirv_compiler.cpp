#include "core/openfl/spirv_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>

#include <cstdlib>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "core/common/install_layout.h"
#include "core/openfl/glsl_text.h"
#include "core/openfl/glslang_includer.h"
#include "core/openfl/glslang_process.h"

namespace openfab::openfl {
namespace {

std::string generatedLine(const std::string& glsl, unsigned line) {
  std::istringstream in(glsl);
  std::string text;
  for (unsigned i = 1; std::getline(in, text); ++i)
    if (i == line) return text;
  return "";
}

// glslang logs "ERROR: <string>:<line>: <message>"; fablet lines become
// diagnostics, the rest is collected for an internal error.
bool reportLog(const std::string& log, const std::string& glsl, Diagnostics& diagnostics, std::string& internal) {
  static const std::regex kLine(R"(^(ERROR|WARNING): ([^:]+):(\d+): (.*)$)");
  bool any = false;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, kLine) || m[1] != "ERROR") continue;
    any = true;
    auto number = static_cast<std::uint32_t>(std::stoul(m[3]));
    if (m[2] == std::to_string(kFabletSourceString)) {
      std::string_view text = diagnostics.source().lineText(number);
      auto column = static_cast<std::uint32_t>(text.find_first_not_of(" \t"));
      SourceRange range{{number, column == std::string_view::npos ? 1u : column + 1}, 1};
      diagnostics.error(range, "GLSL: " + std::string(m[4]));
    } else {
      internal += line + "\n    generated line: " + generatedLine(glsl, number) + "\n";
    }
  }
  if (!any && !log.empty()) internal += log;
  return any || !log.empty();
}

}  // namespace

std::filesystem::path defaultShaderDir() {
  if (const char* dir = std::getenv("OPENFAB_SHADER_DIR"); dir && *dir) return dir;
  return install::dataDir() / "shaders";
}

std::vector<std::uint32_t> compileKernel(const std::string& glsl, const std::string& moduleName,
                                         const std::filesystem::path& shaderDir, Diagnostics& diagnostics) {
  ensureGlslangInitialized();
  glslang::TShader shader(EShLangCompute);
  const char* strings[] = {glsl.c_str()};
  const char* names[] = {moduleName.c_str()};
  shader.setStringsWithLengthsAndNames(strings, nullptr, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  GlslangIncluder includer(shaderDir);
  std::string internal;
  std::size_t errorsBefore = diagnostics.errors().size();
  bool parsed = shader.parse(GetDefaultResources(), 450, false, messages, includer);
  if (!parsed) reportLog(shader.getInfoLog(), glsl, diagnostics, internal);
  glslang::TProgram program;
  if (parsed) {
    program.addShader(&shader);
    if (!program.link(messages)) reportLog(program.getInfoLog(), glsl, diagnostics, internal);
  }
  if (!internal.empty() && diagnostics.errors().size() == errorsBefore)
    throw std::logic_error("OpenFL generated invalid GLSL for " + moduleName + " (shader folder " + shaderDir.string() +
                           "):\n" + internal);
  if (diagnostics.errors().size() != errorsBefore) return {};
  std::vector<std::uint32_t> words;
  spv::SpvBuildLogger logger;
  glslang::SpvOptions options;
  options.disableOptimizer = true;  // lavapipe and GPU drivers optimise themselves
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), words, &logger, &options);
  if (std::string validation = validateSpirv(words); !validation.empty())
    throw std::logic_error("spirv-val rejected " + moduleName + ":\n" + validation);
  return words;
}

std::string validateSpirv(const std::vector<std::uint32_t>& words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
    messages += "word " + std::to_string(position.index) + ": " + message + "\n";
  });
  if (tools.Validate(words)) return "";
  return messages.empty() ? "invalid SPIR-V" : messages;
}

}  // namespace openfab::openfl
