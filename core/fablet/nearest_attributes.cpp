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

// A mesh attribute as the fablet declares it; errors say what is missing.
const geometry::CornerAttribute& meshAttribute(const geometry::TriangleMesh& mesh, const std::string& name,
                                               const std::string& type, const std::string& where) {
  const geometry::CornerAttribute* a = mesh.findAttribute(name);
  if (!a)
    throw InputError(where, "the fablet reads the mesh attribute '" + name +
                                "', which the shape does not have; give the shape an \"attributes\" rule for it");
  const VaryingType t = varyingType(type);
  if (a->components != t.components || a->integer != t.integer)
    throw InputError(where, "the fablet reads mesh attribute '" + name + "' as " + type + ", but the shape's is " +
                                (a->integer ? "int" : "float") +
                                (a->components > 1 ? std::to_string(a->components) : std::string()));
  return *a;
}

// The surface kernel's input records for the 2x2 quad of triangle t, at
// quad `slot` of the chunk.
void writeQuad(const geometry::TriangleMesh& mesh, const std::vector<glm::vec3>& positions, const json& inputs,
               std::uint32_t stride, std::size_t t, std::size_t slot, std::span<std::uint32_t> records,
               const std::vector<const geometry::CornerAttribute*>& attributes) {
  const auto& tri = mesh.triangles[t];
  const glm::vec3 p[3] = {positions[tri[0]], positions[tri[1]], positions[tri[2]]};
  const glm::vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const glm::vec3 cross = glm::cross(e1, e2);
  const glm::vec3 n = glm::length(cross) > 0 ? glm::normalize(cross) : glm::vec3(0, 0, 1);
  const geometry::CornerAttribute* uvAttr = mesh.findAttribute("uv");
  glm::vec2 uv[3] = {};
  if (uvAttr && uvAttr->components == 2 && !uvAttr->integer)
    for (int c = 0; c < 3; ++c)
      uv[c] = {std::bit_cast<float>(uvAttr->corner(t, c)[0]), std::bit_cast<float>(uvAttr->corner(t, c)[1])};
  // dP/du and dP/dv from the triangle's texture parametrisation.
  const glm::vec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  const float det = d1.x * d2.y - d2.x * d1.y;
  glm::vec3 dPdu(0.0f), dPdv(0.0f);
  if (std::abs(det) > 1e-12f) {
    dPdu = (e1 * d2.y - e2 * d1.y) / det;
    dPdv = (e2 * d1.x - e1 * d2.x) / det;
  }
  for (int lane = 0; lane < 4; ++lane) {
    std::uint32_t* r = records.data() + (slot * 4 + lane) * stride;
    // Lane 3 is the parallelogram's fourth corner: floats extrapolate
    // linearly (so quad differences are the triangle's own gradients),
    // integers repeat corner 0.
    auto lerp3 = [&](const glm::vec3* v) { return lane < 3 ? v[lane] : v[1] + v[2] - v[0]; };
    const glm::vec3 pos = lerp3(p);
    const glm::vec2 tex = lane < 3 ? uv[lane] : uv[1] + uv[2] - uv[0];
    const float builtin[14] = {pos.x, pos.y, pos.z, n.x, n.y, n.z, tex.x, tex.y,
                               dPdu.x, dPdu.y, dPdu.z, dPdv.x, dPdv.y, dPdv.z};
    for (int k = 0; k < 14; ++k) r[k] = std::bit_cast<std::uint32_t>(builtin[k]);
    std::size_t a = 0;
    for (const auto& in : inputs) {
      if (in.at("builtin").get<bool>()) continue;
      const geometry::CornerAttribute& attr = *attributes[a++];
      std::uint32_t* out = r + in.at("offset_words").get<std::uint32_t>();
      for (int k = 0; k < attr.components; ++k) {
        if (lane < 3) out[k] = attr.corner(t, lane)[k];
        else if (attr.integer) out[k] = attr.corner(t, 0)[k];
        else
          out[k] = std::bit_cast<std::uint32_t>(std::bit_cast<float>(attr.corner(t, 1)[k]) +
                                                std::bit_cast<float>(attr.corner(t, 2)[k]) -
                                                std::bit_cast<float>(attr.corner(t, 0)[k]));
      }
    }
  }
}

}  // namespace

VaryingType varyingType(const std::string& type) {
  VaryingType t;
  t.integer = type.starts_with("int") || type.starts_with("uint") || type.starts_with("bool");
  if (!type.empty() && type.back() >= '2' && type.back() <= '4') t.components = type.back() - '0';
  return t;
}

NearestAttributes::NearestAttributes(const openfl::CompiledFablet& fablet, const geometry::TriangleMesh& mesh,
                                     const std::vector<glm::vec3>& positions, Kernel* surface, const std::string& where) {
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
    const json& s = r.at("surface");
    const std::uint32_t inStride = s.at("input_stride_words");
    outStride = s.at("output_stride_words");
    std::vector<const geometry::CornerAttribute*> attributes;
    for (const auto& in : s.at("inputs"))
      if (!in.at("builtin").get<bool>())
        attributes.push_back(&meshAttribute(mesh, in.at("name"), in.at("type"), where));
    outputs.resize(corners * outStride);
    // Whole quads per chunk, so a triangle's corners run together.
    const std::size_t quadsPerChunk = surface->capacity() / 4;
    for (std::size_t first = 0; first < mesh.triangles.size(); first += quadsPerChunk) {
      const std::size_t count = std::min(quadsPerChunk, mesh.triangles.size() - first);
      auto records = surface->words("items");
      for (std::size_t t = 0; t < count; ++t)
        writeQuad(mesh, positions, s.at("inputs"), inStride, first + t, t, records, attributes);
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
