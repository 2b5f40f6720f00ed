#include "core/openfl/kernel_abi.h"

#include <algorithm>

#include "core/openfl/std140_layout.h"

namespace openfab::openfl::abi {
namespace {

void add(RecordLayout& layout, const std::string& name, const Type& type) {
  layout.fields.push_back({name, type, layout.stride});
  layout.stride += static_cast<std::uint32_t>(type.components());
}

bool isUserValue(const Param& p) { return p.type.isNumeric(); }

RecordLayout wholeTexels(RecordLayout layout) {
  layout.stride = (layout.stride + kTexelWords - 1) / kTexelWords * kTexelWords;
  return layout;
}

std::uint32_t materialUniforms(const FabletDecl& fablet) {
  std::uint32_t materials = 0;
  for (const VarDecl& u : fablet.uniforms) materials += u.type.isHandle(HandleKind::Material) ? 1 : 0;
  return materials;
}

}  // namespace

RecordLayout surfaceInputLayout(const PhaseDecl& surface) {
  RecordLayout layout;
  Type f3 = Type::vector(ScalarKind::Float, 3);
  add(layout, "position", f3);
  add(layout, "n", f3);
  add(layout, "uv", Type::vector(ScalarKind::Float, 2));
  add(layout, "dPdu", f3);
  add(layout, "dPdv", f3);
  for (const Param& p : surface.varyings)
    if (isUserValue(p) && p.direction == ParamDirection::In) add(layout, p.name, p.type);
  return wholeTexels(layout);
}

RecordLayout surfaceOutputLayout(const PhaseDecl& surface) {
  RecordLayout layout;
  add(layout, "displacement", Type::vector(ScalarKind::Float, 3));
  for (const Param& p : surface.varyings)
    if (isUserValue(p) && p.direction == ParamDirection::Out) add(layout, p.name, p.type);
  return layout;
}

RecordLayout nearestLayout(const PhaseDecl& volume, bool usesDistance) {
  RecordLayout layout;
  if (usesDistance) {
    add(layout, "nearestPoint", Type::vector(ScalarKind::Float, 3));
    add(layout, "signedDistance", Type::scalar(ScalarKind::Float));
  }
  for (const Param& p : volume.varyings)
    if (isUserValue(p) && p.nearest) add(layout, p.name, p.type);
  return wholeTexels(layout);
}

std::uint32_t mixtureCapacity(const FabletDecl& fablet) {
  return std::clamp(materialUniforms(fablet), 1u, kMaxMixtureEntries);
}

std::uint32_t compositionWords(const FabletDecl& fablet) { return std::max(materialUniforms(fablet), 1u); }

std::vector<Binding> moduleBindings(const FabletDecl& fablet, Phase phase, bool interval) {
  std::vector<Binding> b;
  if (phase == Phase::Surface) {
    std::uint32_t in = surfaceInputLayout(fablet.surface).stride;
    b.push_back({BindingRole::Items, BufferKind::Texel, interval ? 2 * in : in});
    b.push_back({BindingRole::Output, BufferKind::Storage,
                 interval ? kIntervalOutputWords : surfaceOutputLayout(fablet.surface).stride});
  } else {
    b.push_back({BindingRole::Items, BufferKind::Texel, kTexelWords});  // ivec4 voxel index
    b.push_back({BindingRole::Output, BufferKind::Storage, compositionWords(fablet)});
  }
  b.push_back({BindingRole::Status, BufferKind::Storage, 0});
  if (phase == Phase::Volume) {
    std::uint32_t stride = nearestLayout(fablet.volume, fablet.volume.uses.distance).stride;
    if (stride > 0) b.push_back({BindingRole::Nearest, BufferKind::Texel, stride});
  }
  if (!std140Layout(fablet.uniforms).members.empty()) b.push_back({BindingRole::Uniforms, BufferKind::Uniform, 0});
  for (const VarDecl& u : fablet.uniforms) {
    if (isTexture(u.type)) {
      b.push_back({BindingRole::Texels, BufferKind::Texel, 0});
      break;
    }
  }
  return b;
}

int bindingOf(const std::vector<Binding>& bindings, BindingRole role) {
  for (std::size_t i = 0; i < bindings.size(); ++i)
    if (bindings[i].role == role) return static_cast<int>(i);
  return -1;
}

std::string kindName(BufferKind kind) {
  switch (kind) {
    case BufferKind::Uniform: return "uniform";
    case BufferKind::Storage: return "storage";
    case BufferKind::Texel: return "texel";
  }
  return "unknown";
}

std::string roleName(BindingRole role) {
  switch (role) {
    case BindingRole::Items: return "items";
    case BindingRole::Output: return "output";
    case BindingRole::Status: return "status";
    case BindingRole::Nearest: return "nearest";
    case BindingRole::Uniforms: return "uniforms";
    case BindingRole::Texels: return "texels";
  }
  return "unknown";
}

}  // namespace openfab::openfl::abi
