#include "core/fablet/nearest_attributes.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "core/fablet/surface_records.h"

namespace openfab::fablet {
namespace {

using nlohmann::json;

const json* findField(const json& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.at("name") == name) return &f;
  return nullptr;
}

}  // namespace

NearestAttributes::NearestAttributes(const openfl::CompiledFablet& fablet, const tessellate::SurfaceFrames& frames,
                                     const std::string& where) {
  const json& r = fablet.reflection;
  for (const auto& v : r.at("volume").at("nearest")) {
    const std::string type = v.at("type");
    const VaryingType t = varyingType(type);
    if (v.at("source") == "surface_output") {
      if (!fablet.surface) throw std::logic_error("fablet " + fablet.name + ": surface outputs without @Surface");
      const json* field = findField(r.at("surface").at("outputs"), v.at("from"));
      if (!field) throw std::logic_error("reflection: no surface output " + v.at("from").get<std::string>());
      fromSurface_.push_back({v.at("offset_words"), field->at("offset_words"), t.components});
    } else {
      MeshVarying out;
      out.offsetWords = v.at("offset_words");
      out.components = t.components;
      out.integer = t.integer;
      out.corners = meshAttribute(frames.mesh(), v.at("from"), type, where).words;
      fromMesh_.push_back(std::move(out));
    }
  }
}

void NearestAttributes::writeMeshAttributes(const NearestPoint& hit, std::uint32_t* record) const {
  const int largest = hit.weights.x >= hit.weights.y && hit.weights.x >= hit.weights.z ? 0
                      : hit.weights.y >= hit.weights.z                                 ? 1
                                                                                       : 2;
  for (const MeshVarying& v : fromMesh_) {
    const std::uint32_t* c = v.corners.data() + std::size_t(hit.triangle) * 3 * v.components;
    std::uint32_t* out = record + v.offsetWords;
    for (int k = 0; k < v.components; ++k) {
      if (v.integer) {
        out[k] = c[largest * v.components + k];
      } else {
        float sum = 0;
        for (int corner = 0; corner < 3; ++corner) sum += hit.weights[corner] * std::bit_cast<float>(c[corner * v.components + k]);
        out[k] = std::bit_cast<std::uint32_t>(sum);
      }
    }
  }
}

void NearestAttributes::writeSurfaceOutputs(const std::uint32_t* output, std::uint32_t* record) const {
  for (const SurfaceVarying& v : fromSurface_) std::copy_n(output + v.outputWords, v.components, record + v.offsetWords);
}

}  // namespace openfab::fablet
