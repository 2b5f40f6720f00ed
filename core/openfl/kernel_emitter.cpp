#include "core/openfl/kernel_emitter.h"

#include "core/openfl/glsl_text.h"
#include "core/openfl/glsl_writer.h"
#include "core/openfl/kernel_abi.h"
#include "core/openfl/kernel_parts.h"
#include "core/openfl/runtime_prelude.h"

namespace openfab::openfl {
namespace {

void userCode(GlslText& out, const FabletDecl& fablet, const PhaseDecl& phase, const std::string& signature) {
  GlslWriter writer(out);
  writer.items(fablet, reachableFunctions(phase));
  writer.phaseFunction(phase, signature);
}

std::string parameterList(const PhaseDecl& phase) {
  std::string s;
  for (const Param& p : phase.varyings) {
    s += s.empty() ? "" : ", ";
    s += (p.direction == ParamDirection::Out ? "out " : "") + glslType(p.type) + " " + glslValueName(p.name);
  }
  return s;
}

const abi::RecordField* fieldNamed(const abi::RecordLayout& layout, const std::string& name, std::size_t from) {
  for (std::size_t i = from; i < layout.fields.size(); ++i)
    if (layout.fields[i].name == name) return &layout.fields[i];
  return nullptr;
}

}  // namespace

std::string emitSurfaceKernel(const FabletDecl& fablet, const KernelOptions& options) {
  const PhaseDecl& phase = fablet.surface;
  std::vector<abi::Binding> bindings = abi::moduleBindings(fablet, Phase::Surface);
  abi::RecordLayout in = abi::surfaceInputLayout(phase);
  abi::RecordLayout out = abi::surfaceOutputLayout(phase);
  GlslText text;
  commonHeader(text, fablet, options, KernelFlavor::Surface, bindings);
  text.append(texelInput(bindings, abi::BindingRole::Items, "oflk_in") +
              storageBuffer(bindings, abi::BindingRole::Output, "writeonly", "OflkSurfaceOutput", "uint oflk_out[];"));
  userCode(text, fablet, phase, "vec3 oflk_surface(" + parameterList(phase) + ")");
  std::string s = "void main() {\n";
  s += "  bool inRange = ofl_dispatch_active();\n";
  s += "  // Lanes past the end still run (on the last vertex) so that quad\n";
  s += "  // neighbours exist for texture footprints; they write nothing.\n";
  s += "  uint local = inRange ? ofl_dispatch_local() : max(ofl_dispatch.count, 1u) - 1u;\n";
  s += fetchRecord("oflk_in", "local * " + wordIndex(in.stride / abi::kTexelWords), in.stride, "rec");
  s += "  OflkSurfaceAttributes attr;\n";
  for (std::size_t i = 0; i < abi::kSurfaceHeaderFields; ++i)
    s += "  attr." + in.fields[i].name + " = " + decodeField(in.fields[i], "rec") + ";\n";
  std::string args = phaseArguments(
      phase, "attr", [](const Param& p) { return glslType(p.type) + " v_" + p.name + " = " + glslType(p.type) + "(0)"; },
      [&](const Param& p) { return decodeField(*fieldNamed(in, p.name, abi::kSurfaceHeaderFields), "rec"); }, s);
  s += "  vec3 displacement = oflk_surface(" + args + ");\n";
  s += "  if (!inRange) return;\n";
  s += "  uint w = local * " + wordIndex(out.stride) + ";\n";
  s += encodeField(out.fields[0], "displacement", "oflk_out", "w");
  for (std::size_t i = 1; i < out.fields.size(); ++i) s += encodeField(out.fields[i], "v_" + out.fields[i].name, "oflk_out", "w");
  s += "  oflk_reportStatus(ofl_dispatch_element());\n}\n";
  text.append(s);
  return text.text();
}

std::string emitVolumeKernel(const FabletDecl& fablet, const KernelOptions& options) {
  const PhaseDecl& phase = fablet.volume;
  std::vector<abi::Binding> bindings = abi::moduleBindings(fablet, Phase::Volume);
  bool distance = phase.uses.distance;
  abi::RecordLayout nearest = abi::nearestLayout(phase, distance);
  GlslText text;
  commonHeader(text, fablet, options, KernelFlavor::Volume, bindings);
  std::string s = texelInput(bindings, abi::BindingRole::Items, "oflk_voxelIndex");
  const std::uint32_t words = abi::compositionWords(fablet);
  s += storageBuffer(bindings, abi::BindingRole::Output, "writeonly", "OflkMixtures", "float oflk_amounts[];");
  if (nearest.stride > 0) s += texelInput(bindings, abi::BindingRole::Nearest, "oflk_nearest");
  if (distance) {
    s += "vec3 oflk_nearestPoint;\nfloat oflk_signedDistance;\n";
    s += "// Exact at the voxel centre; elsewhere measured to the centre's nearest\n";
    s += "// surface point, keeping the centre's inside/outside sign.\n";
    s += "float oflk_distance(vec3 p) {\n  float d = length(p - oflk_nearestPoint);\n  return oflk_signedDistance < 0.0 ? -d : d;\n}\n";
  }
  s += compositionPrelude(fablet);
  text.append(s);
  userCode(text, fablet, phase, "OflkComposition oflk_volume(" + parameterList(phase) + ")");
  s = "void main() {\n";
  s += "  if (!ofl_dispatch_active()) return;\n";
  s += "  uint local = ofl_dispatch_local();\n";
  s += "  OflkVolumeAttributes attr;\n";
  s += "  attr.voxelIndex = ivec3(texelFetch(oflk_voxelIndex, int(local)).xyz);\n";
  s += "  attr.voxelSize = ofl_dispatch.voxelSize.xyz;\n";
  s += "  attr.voxelCenter = ofl_dispatch.origin.xyz + (vec3(attr.voxelIndex) + 0.5) * attr.voxelSize;\n";
  if (nearest.stride > 0)
    s += fetchRecord("oflk_nearest", "local * " + wordIndex(nearest.stride / abi::kTexelWords), nearest.stride, "rec");
  if (distance) {
    s += "  oflk_nearestPoint = " + decodeField(nearest.fields[0], "rec") + ";\n";
    s += "  oflk_signedDistance = " + decodeField(nearest.fields[1], "rec") + ";\n";
  }
  // Volume varyings are never `out` (sema), so no locals are declared.
  std::string args = phaseArguments(
      phase, "attr", [](const Param&) { return std::string(); },
      [&](const Param& p) { return decodeField(*fieldNamed(nearest, p.name, distance ? 2 : 0), "rec"); }, s);
  s += "  OflkComposition mixture = oflk_volume(" + args + ");\n";
  // Every amount at its constant place (abi::compositionWords); the
  // runtime drops those <= 0 and counts the rest.
  for (std::uint32_t i = 0; i < words; ++i) {
    const std::string w = std::to_string(i);
    s += "  oflk_amounts[local * " + std::to_string(words) + "u + " + w + "u] = mixture.amount[" + w + "];\n";
  }
  s += "  oflk_reportStatus(ofl_dispatch_element());\n}\n";
  text.append(s);
  return text.text();
}

}  // namespace openfab::openfl
