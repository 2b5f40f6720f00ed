#include "core/openfl/runtime_prelude.h"

#include <algorithm>
#include <regex>
#include <vector>

#include "core/openfl/glsl_writer.h"
#include "core/openfl/kernel_abi.h"

namespace openfab::openfl {

std::string runtimePrelude(unsigned defaultLoopLimit, std::uint32_t statusBinding) {
  std::string s = "layout(constant_id = " + std::to_string(abi::kLoopLimitConstantId) +
                  ") const uint OFLK_LOOP_LIMIT = " + std::to_string(defaultLoopLimit) + "u;\n";
  s += R"(uint oflk_iterations = 0u;
bool oflk_loopExceeded = false;

// One loop iteration spent; true once the invocation has run out.
bool oflk_loopBudgetExceeded() {
  oflk_iterations += 1u;
  if (oflk_iterations <= OFLK_LOOP_LIMIT) return false;
  oflk_loopExceeded = true;
  return true;
}

struct OflkSurfaceAttributes { vec3 position; vec3 n; vec2 uv; vec3 dPdu; vec3 dPdv; };
struct OflkVolumeAttributes { vec3 voxelCenter; vec3 voxelSize; ivec3 voxelIndex; };
)";
  s += "layout(std430, set = 0, binding = " + std::to_string(statusBinding) +
       ") buffer OflkStatus { uint oflk_statusFlags; uint oflk_statusFirstItem; };\n";
  s += "void oflk_reportStatus(uint element) {\n";
  s += "  uint flags = oflk_loopExceeded ? " + std::to_string(abi::kStatusLoopBudgetExceeded) + "u : 0u;\n";
  s += R"(  if (flags != 0u) {
    atomicOr(oflk_statusFlags, flags);
    atomicMin(oflk_statusFirstItem, element);
  }
}
)";
  return s;
}

std::string compositionPrelude(const FabletDecl& fablet) {
  std::vector<std::string> materials;
  for (const VarDecl& u : fablet.uniforms)
    if (u.type.isHandle(HandleKind::Material)) materials.push_back(glslValueName(u.name));
  std::string k = std::to_string(std::max<std::size_t>(materials.size(), 1));
  std::string s = "struct OflkComposition { float amount[" + k + "]; };\n";
  s += "OflkComposition oflk_compositionEmpty() { OflkComposition c; for (int i = 0; i < " + k +
       "; ++i) c.amount[i] = 0.0; return c; }\n";
  // One `if (slot == u_m) c.amount[i] ... else` arm per material.
  auto chain = [&](const std::string& action) {
    std::string body;
    for (std::size_t i = 0; i < materials.size(); ++i) {
      std::string index = std::to_string(i);
      body += std::string(i ? " else " : "  ") + "if (slot == " + materials[i] + ") " +
              std::regex_replace(action, std::regex("#"), index) + ";";
    }
    return body + "\n";
  };
  s += "void oflk_set(inout OflkComposition c, uint slot, float q) {\n" + chain("c.amount[#] = q") + "}\n";
  s += "void oflk_add(inout OflkComposition c, uint slot, float q) {\n" + chain("c.amount[#] += q") + "}\n";
  s += "float oflk_get(OflkComposition c, uint slot) {\n" + chain("return c.amount[#]") + "  return 0.0;\n}\n";
  s += "void oflk_scale(inout OflkComposition c, float k) { for (int i = 0; i < " + k + "; ++i) c.amount[i] *= k; }\n";
  s += "// Negative amounts mean none, as in the engine's MixtureGrid.\n";
  s += "void oflk_normalize(inout OflkComposition c) {\n  float sum = 0.0;\n  for (int i = 0; i < " + k +
       "; ++i) sum += max(c.amount[i], 0.0);\n  if (sum > 0.0) for (int i = 0; i < " + k +
       "; ++i) c.amount[i] = max(c.amount[i], 0.0) / sum;\n}\n";
  return s;
}

std::string samplingPrelude(bool surfacePhase, bool textures2D, bool textures3D) {
  std::string s;
  if (textures2D && surfacePhase) {
    // Quad neighbours give the filter footprint; `bias` scales it by
    // 2^bias, i.e. shifts the mip level by `bias`.
    s += R"(vec4 oflk_sample2D(OflTexture2D t, vec2 p, float bias) {
  float k = exp2(bias);
  vec2 dx = (subgroupQuadSwapHorizontal(p) - p) * k;
  vec2 dy = (subgroupQuadSwapVertical(p) - p) * k;
  return ofl_texture_trilinear(t, p, dx, dy);
}
)";
  } else if (textures2D) {
    s += "vec4 oflk_sample2D(OflTexture2D t, vec2 p, float level) { return ofl_texture_lod(t, p, level); }\n";
  }
  if (textures3D) {
    // 3D textures are filtered within one explicit level in both phases.
    s += "vec4 oflk_sample3D(OflTexture3D t, vec3 p, float level) {\n"
         "  return ofl_texture_trilinear(t, p, uint(clamp(level, 0.0, float(t.levels) - 1.0)));\n}\n";
  }
  return s;
}

}  // namespace openfab::openfl
