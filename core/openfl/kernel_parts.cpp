#include "core/openfl/kernel_parts.h"

#include "core/openfl/glsl_writer.h"
#include "core/openfl/runtime_prelude.h"
#include "core/openfl/std140_layout.h"

namespace openfab::openfl {

namespace {

const char* const kComponent[] = {".x", ".y", ".z", ".w"};

}  // namespace

std::string wordIndex(std::uint32_t v) { return std::to_string(v) + "u"; }

// One 32-bit word of a record as a scalar of kind `k`, and back.
std::string decodeWord(ScalarKind k, const std::string& word) {
  switch (k) {
    case ScalarKind::Float: return "uintBitsToFloat(" + word + ")";
    case ScalarKind::Int: return "int(" + word + ")";
    case ScalarKind::Uint: return word;
    case ScalarKind::Bool: return "(" + word + " != 0u)";
  }
  return word;
}

std::string encodeScalar(ScalarKind k, const std::string& value) {
  switch (k) {
    case ScalarKind::Float: return "floatBitsToUint(" + value + ")";
    case ScalarKind::Int: return "uint(" + value + ")";
    case ScalarKind::Uint: return value;
    case ScalarKind::Bool: return "(" + value + " ? 1u : 0u)";
  }
  return value;
}

std::string fetchRecord(const std::string& input, const std::string& firstTexel, std::uint32_t words,
                        const std::string& local) {
  std::string s;
  for (std::uint32_t t = 0; t * abi::kTexelWords < words; ++t)
    s += "  uvec4 " + local + std::to_string(t) + " = texelFetch(" + input + ", int(" + firstTexel + " + " + wordIndex(t) +
         "));\n";
  return s;
}

std::string decodeField(const abi::RecordField& f, const std::string& local) {
  std::string s = glslType(f.type) + "(";
  for (int c = 0; c < f.type.components(); ++c) {
    const std::uint32_t word = f.offset + std::uint32_t(c);
    s += (c ? ", " : "") +
         decodeWord(f.type.scalarKind(), local + std::to_string(word / abi::kTexelWords) + kComponent[word % abi::kTexelWords]);
  }
  return s + ")";
}

std::string encodeField(const abi::RecordField& f, const std::string& value, const std::string& buffer, const std::string& base) {
  std::string s;
  for (int c = 0; c < f.type.components(); ++c) {
    std::string component = f.type.isScalar() ? value : value + kComponent[c];
    s += "  " + buffer + "[" + base + " + " + wordIndex(f.offset + c) + "] = " + encodeScalar(f.type.scalarKind(), component) + ";\n";
  }
  return s;
}

// Header, resources and runtime shared by all kernels.
void commonHeader(GlslText& out, const FabletDecl& fablet, const KernelOptions& options, KernelFlavor flavor,
                  const std::vector<abi::Binding>& bindings) {
  bool surface = flavor != KernelFlavor::Volume;
  // Only the kernel that samples gets sampling code (the interval kernel
  // bounds samples instead of taking them).
  bool samples = flavor == KernelFlavor::Surface ? fablet.surface.uses.textures
                 : flavor == KernelFlavor::Volume ? fablet.volume.uses.textures
                                                  : false;
  bool quads = flavor == KernelFlavor::Surface && samples;
  std::string s = "#version 450\n#extension GL_GOOGLE_include_directive : require\n";
  if (quads) s += "#extension GL_KHR_shader_subgroup_quad : require\n";
  static const char* const kFlavor[] = {", @Surface", ", @Volume", ", interval @Surface"};
  s += "// OpenFL fablet " + fablet.name + kFlavor[static_cast<int>(flavor)] + " kernel, ABI " +
       std::to_string(abi::kVersion) + "\n";
  if (int texels = abi::bindingOf(bindings, abi::BindingRole::Texels); texels >= 0)
    s += "#define OFL_TEXTURE_BINDING " + std::to_string(texels) + "\n";
  if (!surface) s += "#define OFL_DISPATCH_PUSH_FIELDS vec4 origin; vec4 voxelSize;\n";
  s += "#include \"openfl/dispatch.glsl\"\n#include \"openfl/stdlib.glsl\"\n";
  out.append(s);
  out.resumeAfterIncludes();
  s.clear();
  s += runtimePrelude(options.loopLimit, static_cast<std::uint32_t>(abi::bindingOf(bindings, abi::BindingRole::Status)));
  Std140Block block = std140Layout(fablet.uniforms);
  bool has2D = false, has3D = false;
  if (int ubo = abi::bindingOf(bindings, abi::BindingRole::Uniforms); ubo >= 0) {
    s += "layout(std140, set = 0, binding = " + std::to_string(ubo) + ") uniform OflkUniforms {\n";
    for (const Std140Member& m : block.members) {
      has2D = has2D || m.uniform->type.isHandle(HandleKind::ImageTexture2D);
      has3D = has3D || m.uniform->type.isHandle(HandleKind::ImageTexture3D);
      s += "  layout(offset = " + std::to_string(m.offset) + ") " + glslType(m.uniform->type) +
           glslDeclarator(m.uniform->type, glslValueName(m.uniform->name)) + ";\n";
    }
    s += "};\n";
  }
  if (samples) s += samplingPrelude(surface, has2D, has3D);
  out.append(s);
}

std::string phaseArguments(const PhaseDecl& phase, const std::string& attributes,
                           const std::function<std::string(const Param&)>& outLocal,
                           const std::function<std::string(const Param&)>& input, std::string& declarations) {
  std::string args;
  for (const Param& p : phase.varyings) {
    args += args.empty() ? "" : ", ";
    if (p.type.isHandle()) {
      args += attributes;
    } else if (p.direction == ParamDirection::Out) {
      declarations += "  " + outLocal(p) + ";\n";
      args += "v_" + p.name;
    } else {
      args += input(p);
    }
  }
  return args;
}

std::string storageBuffer(const std::vector<abi::Binding>& bindings, abi::BindingRole role, const std::string& access,
                          const std::string& blockName, const std::string& member) {
  return "layout(std430, set = 0, binding = " + std::to_string(abi::bindingOf(bindings, role)) + ") " + access +
         " buffer " + blockName + " { " + member + " };\n";
}

std::string texelInput(const std::vector<abi::Binding>& bindings, abi::BindingRole role, const std::string& name) {
  return "layout(set = 0, binding = " + std::to_string(abi::bindingOf(bindings, role)) + ") uniform usamplerBuffer " +
         name + ";\n";
}

}  // namespace openfab::openfl
