#include "core/fablet/nearest_attributes.h"

#include <algorithm>
#include <bit>

#include <glm/geometric.hpp>

#include "core/common/error.h"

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
                                     Kernel* surface, const std::string& where) {
  const geometry::TriangleMesh& mesh = frames.mesh();
  const json& r = fablet.reflection;
  const json& nearest = r.at("volume").at("nearest");
  if (nearest.empty()) return;
  const std::size_t corners = mesh.triangles.size() * 3;

  // Surface outputs by name, filled by running the kernel once over all
  // triangles (only if a varying reads one).
  std::vector<std::uint32_t> outputs;
  std::uint32_t outStride = 0;
  const bool needSurface = std::any_of(nearest.begin(), nearest.end(),
                                       [](const json& v) { return v.at("source") == "surface_output"; });
  if (needSurface) {
    if (!surface) throw std::logic_error("fablet " + fablet.name + ": surface outputs without a surface kernel");
    const SurfaceRecords records(fablet, frames, where);
    outStride = r.at("surface").at("output_stride_words");
    outputs.resize(corners * outStride);
    // Whole quads per chunk, so a triangle's corners run together.
    const std::size_t quadsPerChunk = surface->capacity() / 4;
    for (std::size_t first = 0; first < mesh.triangles.size(); first += quadsPerChunk) {
      const std::size_t count = std::min(quadsPerChunk, mesh.triangles.size() - first);
      auto items = surface->words("items");
      // Lane 3 is the parallelogram's fourth corner, so quad differences
      // are the triangle's own gradients and filter widths follow its size.
      const glm::dvec3 lanes[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 1, 1}};
      for (std::size_t t = 0; t < count; ++t)
        for (int lane = 0; lane < 4; ++lane)
          records.write(static_cast<std::uint32_t>(first + t), lanes[lane], lane < 3 ? lane : 0,
                        items.data() + (t * 4 + lane) * records.stride());
      surface->run(static_cast<std::uint32_t>(count * 4));
      auto out = surface->words("output");
      for (std::size_t t = 0; t < count; ++t)
        for (int c = 0; c < 3; ++c)
          std::copy_n(out.data() + (t * 4 + c) * outStride, outStride,
                      outputs.data() + ((first + t) * 3 + c) * outStride);
    }
  }

  for (const auto& v : nearest) {
    Varying out;
    out.offsetWords = v.at("offset_words");
    const std::string type = v.at("type");
    const VaryingType t = varyingType(type);
    out.components = t.components;
    out.integer = t.integer;
    out.corners.resize(corners * out.components);
    if (v.at("source") == "surface_output") {
      const json* field = findField(r.at("surface").at("outputs"), v.at("from"));
      if (!field) throw std::logic_error("reflection: no surface output " + v.at("from").get<std::string>());
      const std::uint32_t offset = field->at("offset_words");
      for (std::size_t c = 0; c < corners; ++c)
        std::copy_n(outputs.data() + c * outStride + offset, out.components, out.corners.data() + c * out.components);
    } else {
      out.corners = meshAttribute(mesh, v.at("name"), type, where).words;
    }
    varyings_.push_back(std::move(out));
  }
}

void NearestAttributes::write(const NearestPoint& hit, std::uint32_t* record) const {
  const int largest = hit.weights.x >= hit.weights.y && hit.weights.x >= hit.weights.z ? 0
                      : hit.weights.y >= hit.weights.z                                 ? 1
                                                                                       : 2;
  for (const Varying& v : varyings_) {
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

}  // namespace openfab::fablet
