#include "core/fablet/surface_records.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/common/error.h"

namespace openfab::fablet {
namespace {

constexpr std::uint32_t kBuiltinWords = 14;  // position, normal, uv, dPdu, dPdv

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }
float value(std::uint32_t w) { return std::bit_cast<float>(w); }

}  // namespace

VaryingType varyingType(const std::string& type) {
  VaryingType t;
  t.integer = type.starts_with("int") || type.starts_with("uint") || type.starts_with("bool");
  if (!type.empty() && type.back() >= '2' && type.back() <= '4') t.components = type.back() - '0';
  return t;
}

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

SurfaceRecords::SurfaceRecords(const openfl::CompiledFablet& fablet, const tessellate::SurfaceFrames& frames,
                               const std::string& where)
    : frames_(frames) {
  const nlohmann::json& s = fablet.reflection.at("surface");
  stride_ = s.at("input_stride_words");
  const geometry::TriangleMesh& mesh = frames.mesh();
  if (const auto* uv = mesh.findAttribute("uv"); uv && uv->components == 2 && !uv->integer) uv_ = uv;
  for (const auto& in : s.at("inputs"))
    if (!in.at("builtin").get<bool>())
      attributes_.push_back({&meshAttribute(mesh, in.at("name"), in.at("type"), where), in.at("offset_words")});
}

SurfaceRecords::Triangle SurfaceRecords::triangle(std::uint32_t t) const {
  Triangle tri;
  tri.t = t;
  for (int c = 0; c < 3; ++c) {
    tri.corner[c] = frames_.corner(t, c);
    tri.normal[c] = frames_.cornerNormal(t, c);
    if (uv_) tri.uv[c] = {value(uv_->corner(t, c)[0]), value(uv_->corner(t, c)[1])};
  }
  // dP/du and dP/dv from the triangle's texture parametrisation.
  const glm::vec3 e1 = glm::vec3(tri.corner[1] - tri.corner[0]);
  const glm::vec3 e2 = glm::vec3(tri.corner[2] - tri.corner[0]);
  const glm::vec2 d1 = tri.uv[1] - tri.uv[0], d2 = tri.uv[2] - tri.uv[0];
  const float det = d1.x * d2.y - d2.x * d1.y;
  if (std::abs(det) > 1e-12f) {
    tri.dPdu = (e1 * d2.y - e2 * d1.y) / det;
    tri.dPdv = (e2 * d1.x - e1 * d2.x) / det;
  }
  return tri;
}

void SurfaceRecords::write(const Triangle& tri, const glm::dvec3& w, int integerCorner, std::uint32_t* r) const {
  // As SurfaceFrames::position and ::normal compute them, term by term.
  const glm::dvec3 pos = tri.corner[0] * w[0] + tri.corner[1] * w[1] + tri.corner[2] * w[2];
  glm::vec3 n = tri.normal[0] * float(w[0]) + tri.normal[1] * float(w[1]) + tri.normal[2] * float(w[2]);
  const float length = glm::length(n);
  n = length > 0 ? n / length : tri.normal[0];
  const glm::vec2 tex = tri.uv[0] * float(w[0]) + tri.uv[1] * float(w[1]) + tri.uv[2] * float(w[2]);
  const float builtin[kBuiltinWords] = {float(pos.x),  float(pos.y),  float(pos.z),  n.x,          n.y,
                                        n.z,           tex.x,         tex.y,         tri.dPdu.x,   tri.dPdu.y,
                                        tri.dPdu.z,    tri.dPdv.x,    tri.dPdv.y,    tri.dPdv.z};
  for (std::uint32_t k = 0; k < kBuiltinWords; ++k) r[k] = bits(builtin[k]);
  for (const Attribute& a : attributes_) {
    std::uint32_t* out = r + a.offsetWords;
    for (int k = 0; k < a.values->components; ++k) {
      if (a.values->integer) {
        out[k] = a.values->corner(tri.t, integerCorner)[k];
      } else {
        float sum = 0;
        for (int c = 0; c < 3; ++c) sum += float(w[c]) * value(a.values->corner(tri.t, c)[k]);
        out[k] = bits(sum);
      }
    }
  }
}

void SurfaceRecords::writeBounds(std::uint32_t t, std::uint32_t* lo, std::uint32_t* hi) const {
  // Corner records bound every float field that interpolates linearly; the
  // per-triangle fields (dP/du, dP/dv) are the same in all three.
  std::vector<std::uint32_t> corner(std::size_t(3) * stride_);
  const Triangle tri = triangle(t);
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 w(0.0);
    w[c] = 1.0;
    write(tri, w, c, corner.data() + std::size_t(c) * stride_);
  }
  std::vector<bool> integer(stride_, false);
  for (const Attribute& a : attributes_)
    if (a.values->integer)
      for (int k = 0; k < a.values->components; ++k) integer[a.offsetWords + k] = true;
  for (std::uint32_t k = 0; k < stride_; ++k) {
    const std::uint32_t* w[3] = {&corner[k], &corner[stride_ + k], &corner[2 * stride_ + k]};
    if (integer[k]) {
      const std::int32_t v[3] = {std::int32_t(*w[0]), std::int32_t(*w[1]), std::int32_t(*w[2])};
      lo[k] = std::uint32_t(std::min({v[0], v[1], v[2]}));
      hi[k] = std::uint32_t(std::max({v[0], v[1], v[2]}));
    } else {
      lo[k] = bits(std::min({value(*w[0]), value(*w[1]), value(*w[2])}));
      hi[k] = bits(std::max({value(*w[0]), value(*w[1]), value(*w[2])}));
    }
  }
  // A normalised blend of the corner normals can leave their hull: it is
  // the hull scaled by up to 1 / |blend|, and |blend|^2 >= the smallest dot
  // product between corner normals. Widen accordingly, or to [-1, 1].
  float minDot = 1.0f;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) minDot = std::min(minDot, glm::dot(frames_.cornerNormal(t, a), frames_.cornerNormal(t, b)));
  const float scale = minDot > 0.05f ? 1.0f / std::sqrt(minDot) : 0.0f;
  for (std::uint32_t k = 3; k < 6; ++k) {
    float l = value(lo[k]), h = value(hi[k]);
    if (scale == 0.0f) {
      l = -1.0f;
      h = 1.0f;
    } else {
      l = std::max(-1.0f, std::min(l, l * scale));
      h = std::min(1.0f, std::max(h, h * scale));
    }
    // A float ulp of slack for the kernel's own normalisation.
    lo[k] = bits(std::nextafter(l, -2.0f));
    hi[k] = bits(std::nextafter(h, 2.0f));
  }
}

}  // namespace openfab::fablet
