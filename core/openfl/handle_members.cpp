#include "core/openfl/handle_members.h"

namespace openfab::openfl {
namespace {

Type f() { return Type::scalar(ScalarKind::Float); }
Type fv(int n) { return Type::vector(ScalarKind::Float, n); }
Type material() { return Type::handle(HandleKind::Material); }

std::vector<HandleMethod> buildMethods() {
  std::vector<HandleMethod> methods;
  static constexpr std::string_view kSample[] = {"Sample1", "Sample2", "Sample3", "Sample4"};
  for (int channels = 1; channels <= 4; ++channels) {
    Type result = channels == 1 ? f() : fv(channels);
    std::string_view name = kSample[channels - 1];
    // (u, v) samples at the automatic level; a third argument biases it.
    methods.push_back({HandleKind::ImageTexture2D, name, result, {f(), f()}, false, "oflk_sample2D", channels});
    methods.push_back({HandleKind::ImageTexture2D, name, result, {f(), f(), f()}, false, "oflk_sample2D", channels});
    methods.push_back({HandleKind::ImageTexture3D, name, result, {f(), f(), f()}, false, "oflk_sample3D", channels});
    methods.push_back({HandleKind::ImageTexture3D, name, result, {f(), f(), f(), f()}, false, "oflk_sample3D", channels});
  }
  const HandleKind mc = HandleKind::MaterialComposition;
  methods.push_back({mc, "Set", Type::voidType(), {material(), f()}, true, "oflk_set", 0});
  methods.push_back({mc, "Add", Type::voidType(), {material(), f()}, true, "oflk_add", 0});
  methods.push_back({mc, "Scale", Type::voidType(), {f()}, true, "oflk_scale", 0});
  methods.push_back({mc, "Normalize", Type::voidType(), {}, true, "oflk_normalize", 0});
  methods.push_back({mc, "Get", f(), {material()}, false, "oflk_get", 0});
  return methods;
}

const std::vector<HandleMethod>& allMethods() {
  static const std::vector<HandleMethod> methods = buildMethods();
  return methods;
}

}  // namespace

std::vector<const HandleMethod*> handleMethods(HandleKind receiver, std::string_view name) {
  std::vector<const HandleMethod*> found;
  for (const HandleMethod& m : allMethods())
    if (m.receiver == receiver && m.name == name) found.push_back(&m);
  return found;
}

std::string handleMethodNames(HandleKind receiver) {
  std::string names;
  for (const HandleMethod& m : allMethods()) {
    if (m.receiver != receiver || names.find(m.name) != std::string::npos) continue;
    if (!names.empty()) names += ", ";
    names += m.name;
  }
  return names.empty() ? "none" : names;
}

const std::vector<HandleAttribute>& handleAttributes(HandleKind owner) {
  static const std::vector<HandleAttribute> surface = {
      {HandleKind::SurfaceAttributes, "position", fv(3)}, {HandleKind::SurfaceAttributes, "n", fv(3)},
      {HandleKind::SurfaceAttributes, "uv", fv(2)},       {HandleKind::SurfaceAttributes, "dPdu", fv(3)},
      {HandleKind::SurfaceAttributes, "dPdv", fv(3)},
  };
  static const std::vector<HandleAttribute> volume = {
      {HandleKind::VolumeAttributes, "voxelCenter", fv(3)},
      {HandleKind::VolumeAttributes, "voxelSize", fv(3)},
      {HandleKind::VolumeAttributes, "voxelIndex", Type::vector(ScalarKind::Int, 3)},
  };
  static const std::vector<HandleAttribute> none;
  if (owner == HandleKind::SurfaceAttributes) return surface;
  if (owner == HandleKind::VolumeAttributes) return volume;
  return none;
}

const HandleAttribute* handleAttribute(HandleKind owner, std::string_view name) {
  for (const HandleAttribute& a : handleAttributes(owner))
    if (a.name == name) return &a;
  return nullptr;
}

}  // namespace openfab::openfl
