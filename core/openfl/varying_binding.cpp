#include "core/openfl/varying_binding.h"

#include "core/openfl/surface_copies.h"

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
    std::string output;
    if (surfaceVarying(fablet, v.name + "Out", ParamDirection::Out)) output = v.name + "Out";
    else if (surfaceVarying(fablet, v.name, ParamDirection::Out)) output = v.name;
    if (output.empty()) bindings.push_back({&v, false, v.name, {}});
    else if (std::optional<std::string> input = copiedInput(fablet.surface, output)) bindings.push_back({&v, false, *input, output});
    else bindings.push_back({&v, true, output, {}});
  }
  return bindings;
}

void checkVaryingBindings(const FabletDecl& fablet, Diagnostics& diagnostics) {
  for (const VolumeVaryingBinding& b : bindVolumeVaryings(fablet)) {
    // A copy has its input's type: name the output, which is what the
    // volume varying was matched with.
    const bool output = b.fromSurfaceOutput || !b.copiedOutput.empty();
    const std::string& name = b.copiedOutput.empty() ? b.sourceName : b.copiedOutput;
    const Param* source = surfaceVarying(fablet, name, output ? ParamDirection::Out : ParamDirection::In);
    if (!source || source->type.isError() || b.varying->type.isError() || source->type == b.varying->type) continue;
    diagnostics.error(b.varying->range, "@nearest varying '" + b.varying->name + "' is " + b.varying->type.name() +
                                            " but " + (output ? "surface output '" : "mesh attribute '") + name +
                                            "' is " + source->type.name());
  }
}

}  // namespace openfab::openfl
