#include "core/openfl/glslang_process.h"

#include <glslang/Public/ShaderLang.h>

#include <mutex>

namespace openfab::openfl {

void ensureGlslangInitialized() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

}  // namespace openfab::openfl
