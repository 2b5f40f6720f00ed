#include "core/gpu/glsl_compiler.h"

#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include "core/gpu/gpu_error.h"

namespace openfab::gpu {
namespace {

namespace fs = std::filesystem;

// Resolves "" includes next to the including file first, then in the
// include root, like a C preprocessor with one -I.
class FileIncluder : public glslang::TShader::Includer {
 public:
  explicit FileIncluder(fs::path root) : root_(std::move(root)) {}

  IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
    // The top-level source has a bare name, not a path: its includes must
    // not resolve against whatever the working directory holds.
    fs::path here = fs::path(includer).parent_path();
    if (!here.empty())
      if (auto* r = load(here / header)) return r;
    return load(root_ / header);
  }
  IncludeResult* includeSystem(const char* header, const char*, size_t) override { return load(root_ / header); }
  void releaseInclude(IncludeResult* result) override {
    if (result == nullptr) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

 private:
  IncludeResult* load(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return nullptr;
    std::ostringstream text;
    text << in.rdbuf();
    auto* content = new std::string(text.str());
    return new IncludeResult(path.lexically_normal().string(), content->data(), content->size(), content);
  }

  fs::path root_;
};

// glslang keeps process-wide tables; one initialisation, and one compile at
// a time because its symbol-table setup is not documented as thread-safe.
std::mutex& compilerMutex() {
  static std::mutex mutex;
  static bool initialised = glslang::InitializeProcess();
  (void)initialised;
  return mutex;
}

}  // namespace

std::vector<std::uint32_t> compileGlslCompute(std::string_view source, const fs::path& includeDir,
                                              std::string_view sourceName) {
  std::lock_guard lock(compilerMutex());
  glslang::TShader shader(EShLangCompute);
  const char* text = source.data();
  const int length = int(source.size());
  std::string name(sourceName);
  const char* names = name.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  FileIncluder includer(includeDir);
  const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 450, ENoProfile, false, false, messages, includer))
    throw ShaderBuildError("GLSL compile of " + name + " failed:\n" + shader.getInfoLog());
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throw ShaderBuildError("GLSL link of " + name + " failed:\n" + program.getInfoLog());
  std::vector<std::uint32_t> spirv;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv, &logger);
  if (spirv.empty()) throw ShaderBuildError("SPIR-V generation for " + name + " failed:\n" + logger.getAllMessages());
  return spirv;
}

fs::path standardShaderDir() {
  // An installed or relocated tree points here; the build tree default is
  // the source checkout.
  if (const char* dir = std::getenv("OPENFAB_SHADER_DIR"); dir != nullptr && *dir != '\0') return dir;
  return OPENFAB_SHADER_DIR;
}

}  // namespace openfab::gpu
