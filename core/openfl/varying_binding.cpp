#include "core/openfl/varying_binding.h"

namespace openfab::openfl {
namespace {

bool isUserVarying(const Param& p) { return p.type.isNumeric() || p.type.isError(); }

const Param* surfaceVarying(const FabletDecl& fablet, const std::string& name, ParamDirection direction) {
  if (!fablet.surface.present) return nullptr;
  for (const Param& p : fablet.surface.varyings)
    if (p.name == name && p.direction == direction && isUserVarying(p)) return &p;
  return nullptr;
}

}  // namespace

std::vector<VolumeVaryingBinding> bindVolumeVaryings(const FabletDecl& fablet) {
  std::vector<VolumeVaryingBinding> bindings;
  if (!fablet.volume.present) return bindings;
  for (const Param& v : fablet.volume.varyings) {
    if (!v.nearest || !isUserVarying(v)) continue;
    if (surfaceVarying(fablet, v.name + "Out", ParamDirection::Out)) bindings.push_back({&v, true, v.name + "Out"});
    else if (surfaceVarying(fablet, v.name, ParamDirection::Out)) bindings.push_back({&v, true, v.name});
    else bindings.push_back({&v, false, v.name});
  }
  return bindings;
}

void checkVaryingBindings(const FabletDecl& fablet, Diagnostics& diagnostics) {
  for (const VolumeVaryingBinding& b : bindVolumeVaryings(fablet)) {
    const Param* source = b.fromSurfaceOutput ? surfaceVarying(fablet, b.sourceName, ParamDirection::Out)
                                              : surfaceVarying(fablet, b.sourceName, ParamDirection::In);
    if (!source || source->type.isError() || b.varying->type.isError() || source->type == b.varying->type) continue;
    diagnostics.error(b.varying->range, "@nearest varying '" + b.varying->name + "' is " + b.varying->type.name() +
                                            " but " + (b.fromSurfaceOutput ? "surface output '" : "mesh attribute '") +
                                            b.sourceName + "' is " + source->type.name());
  }
}

}  // namespace openfab::openfl
