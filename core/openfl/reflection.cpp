#include "core/openfl/reflection.h"

#include "core/openfl/distance_band.h"
#include "core/openfl/std140_layout.h"
#include "core/openfl/varying_binding.h"

namespace openfab::openfl {
namespace {

using nlohmann::json;

std::string uniformKind(const Type& t) {
  if (t.isHandle(HandleKind::Material)) return "material";
  if (t.isHandle(HandleKind::ImageTexture2D)) return "texture2d";
  if (t.isHandle(HandleKind::ImageTexture3D)) return "texture3d";
  return "value";
}

json structFields(const Type& t) {
  json fields = json::array();
  std::uint32_t offset = 0;
  for (const StructField& f : t.structType()->fields) {
    std::uint32_t align = std140Alignment(f.type);
    offset = (offset + align - 1) / align * align;
    json field = {{"name", f.name}, {"type", f.type.name()}, {"offset", offset}};
    if (f.type.isStruct()) field["fields"] = structFields(f.type);
    fields.push_back(field);
    offset += std140Size(f.type);
  }
  return fields;
}

// `builtins` leading fields are pipeline-supplied (SurfaceAttributes,
// displacement), the rest are the fablet's varyings.
json record(const abi::RecordLayout& layout, std::size_t builtins) {
  json fields = json::array();
  for (std::size_t i = 0; i < layout.fields.size(); ++i) {
    const abi::RecordField& f = layout.fields[i];
    fields.push_back({{"name", f.name}, {"type", f.type.name()}, {"offset_words", f.offset}, {"builtin", i < builtins}});
  }
  return fields;
}

json bindings(const FabletDecl& fablet, Phase phase, bool interval = false) {
  json list = json::array();
  std::vector<abi::Binding> b = abi::moduleBindings(fablet, phase, interval);
  for (std::size_t i = 0; i < b.size(); ++i) {
    json entry = {{"binding", i}, {"role", abi::roleName(b[i].role)}, {"kind", abi::kindName(b[i].kind)}};
    if (b[i].elementWords > 0) entry["element_words"] = b[i].elementWords;
    list.push_back(entry);
  }
  return list;
}

}  // namespace

json reflect(const FabletDecl& fablet, const CompileOptions& options, const CompiledFablet& compiled,
             const std::string& intervalUnavailable) {
  json r;
  r["abi_version"] = abi::kVersion;
  r["fablet"] = fablet.name;
  r["content_hash"] = compiled.contentHash;
  r["workgroup_size_constant_id"] = 0;
  r["loop_limit"] = {{"constant_id", abi::kLoopLimitConstantId}, {"default", options.loopLimit}};
  r["status_flags"] = {{"loop_budget_exceeded", abi::kStatusLoopBudgetExceeded}};

  Std140Block block = std140Layout(fablet.uniforms);
  json uniforms = json::array(), materials = json::array(), textures = json::array();
  for (const Std140Member& m : block.members) {
    const Type& t = m.uniform->type;
    json u = {{"name", m.uniform->name}, {"type", t.name()}, {"kind", uniformKind(t)}, {"offset", m.offset}, {"size", m.size}};
    if (m.arrayStride) u["array_stride"] = m.arrayStride;
    if (m.matrixStride) u["matrix_stride"] = m.matrixStride;
    if (t.isStruct()) u["fields"] = structFields(t);
    if (t.isArray() && t.element().isStruct()) u["fields"] = structFields(t.element());
    uniforms.push_back(u);
    if (t.isHandle(HandleKind::Material)) materials.push_back(m.uniform->name);
    if (isTexture(t)) textures.push_back({{"name", m.uniform->name}, {"type", t.name()}, {"offset", m.offset}});
  }
  r["uniforms"] = uniforms;
  r["uniform_buffer_size"] = block.size;
  r["materials"] = materials;
  r["textures"] = textures;

  bool usesDistance = fablet.volume.present && fablet.volume.uses.distance;
  std::vector<VolumeVaryingBinding> nearest = bindVolumeVaryings(fablet);
  r["uses_distance"] = usesDistance;
  r["uses_nearest"] = !nearest.empty();
  r["distance_band"] = distanceBand(fablet);

  if (fablet.surface.present) {
    abi::RecordLayout in = abi::surfaceInputLayout(fablet.surface);
    abi::RecordLayout out = abi::surfaceOutputLayout(fablet.surface);
    r["surface"] = {{"module", "surface.spv"},
                    {"bindings", bindings(fablet, Phase::Surface)},
                    {"push_constant_bytes", abi::kSurfacePushBytes},
                    {"input_stride_words", in.stride},
                    {"inputs", record(in, abi::kSurfaceHeaderFields)},
                    {"output_stride_words", out.stride},
                    {"outputs", record(out, 1)},
                    {"requires_subgroup_quad", fablet.surface.uses.textures}};
  } else {
    r["surface"] = nullptr;
  }
  if (compiled.intervalSurface) {
    r["interval_surface"] = {{"module", "interval_surface.spv"},
                             {"bindings", bindings(fablet, Phase::Surface, true)},
                             {"push_constant_bytes", abi::kSurfacePushBytes},
                             {"input", "per patch: the surface input record of the patch's lowest values, then of its highest"},
                             {"output_words", abi::kIntervalOutputWords}};
  } else {
    r["interval_surface"] = nullptr;
  }
  if (fablet.surface.present)
    r["interval_surface_unavailable"] = intervalUnavailable.empty() ? json(nullptr) : json(intervalUnavailable);
  if (fablet.volume.present) {
    abi::RecordLayout layout = abi::nearestLayout(fablet.volume, usesDistance);
    json varyings = json::array();
    for (const VolumeVaryingBinding& b : nearest) {
      for (const abi::RecordField& f : layout.fields) {
        if (f.name != b.varying->name || (usesDistance && &f - layout.fields.data() < 2)) continue;
        json entry = {{"name", f.name}, {"type", f.type.name()}, {"offset_words", f.offset},
                      {"source", b.fromSurfaceOutput ? "surface_output" : "mesh_attribute"}, {"from", b.sourceName}};
        if (!b.copiedOutput.empty()) entry["copied_by"] = b.copiedOutput;
        varyings.push_back(entry);
      }
    }
    r["volume"] = {{"module", "volume.spv"},
                   {"bindings", bindings(fablet, Phase::Volume)},
                   {"push_constant_bytes", abi::kVolumePushBytes},
                   {"origin_offset", abi::kVolumeOriginOffset},
                   {"voxel_size_offset", abi::kVolumeVoxelSizeOffset},
                   {"nearest_stride_words", layout.stride},
                   {"nearest", varyings},
                   {"mixture_capacity", abi::mixtureCapacity(fablet)},
                   {"mixture_record_words", abi::compositionWords(fablet)}};
  } else {
    r["volume"] = nullptr;
  }
  return r;
}

}  // namespace openfab::openfl
