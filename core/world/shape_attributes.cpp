#include "core/world/shape_attributes.h"

#include <bit>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/error.h"

namespace openfab::world {
namespace {

using geometry::CornerAttribute;
using geometry::TriangleMesh;

CornerAttribute project(const JsonFields& f, const TriangleMesh& mesh, const std::string& name) {
  const std::string axes = f.string("project");
  auto axis = [&](char c) {
    if (c < 'x' || c > 'z') f.fail("project", "expected two of x, y, z (such as \"xy\"), got '" + axes + "'");
    return c - 'x';
  };
  if (axes.size() != 2 || axes[0] == axes[1]) f.fail("project", "expected two different axes such as \"xy\", got '" + axes + "'");
  const int a = axis(axes[0]), b = axis(axes[1]);
  const geometry::Box3 box = mesh.bounds();
  const glm::dvec3 size = box.size();
  if (size[a] <= 0 || size[b] <= 0) f.fail("project", "the shape is flat along '" + axes + "'; choose other axes");
  CornerAttribute out{name, 2, false, {}};
  out.words.reserve(mesh.triangles.size() * 6);
  for (const auto& t : mesh.triangles)
    for (std::uint32_t v : t) {
      const glm::dvec3& p = mesh.positions[v];
      out.words.push_back(std::bit_cast<std::uint32_t>(float((p[a] - box.lo[a]) / size[a])));
      out.words.push_back(std::bit_cast<std::uint32_t>(float((p[b] - box.lo[b]) / size[b])));
    }
  return out;
}

CornerAttribute byNormal(const JsonFields& f, const TriangleMesh& mesh, const std::string& name) {
  const nlohmann::json& list = f.at("by_normal");
  if (!list.is_array() || list.empty()) f.fail("by_normal", "expected a list of directions [[x, y, z], ...]");
  std::vector<glm::dvec3> directions;
  for (const auto& d : list) {
    if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() || !d[2].is_number())
      f.fail("by_normal", "each direction must be 3 numbers, got " + d.dump());
    const glm::dvec3 v(d[0].get<double>(), d[1].get<double>(), d[2].get<double>());
    if (glm::length(v) == 0) f.fail("by_normal", "a direction must not be zero");
    directions.push_back(glm::normalize(v));
  }
  const int otherwise = f.integer("otherwise", -1);
  // 45 degrees: the six faces of a box each match one axis direction, and
  // a tessellated curved face keeps one tag up to its rim.
  const double cosLimit = std::sqrt(0.5);
  CornerAttribute out{name, 1, true, {}};
  out.words.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 n = glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    int tag = otherwise;
    if (glm::length(n) > 0)
      for (std::size_t i = 0; i < directions.size(); ++i)
        if (glm::dot(glm::normalize(n), directions[i]) >= cosLimit) {
          tag = static_cast<int>(i);
          break;
        }
    for (int c = 0; c < 3; ++c) out.words.push_back(static_cast<std::uint32_t>(tag));
  }
  return out;
}

CornerAttribute constant(const JsonFields& f, const TriangleMesh& mesh, const std::string& name) {
  const nlohmann::json& v = f.at("value");
  std::vector<float> values;
  if (v.is_number()) values.push_back(v.get<float>());
  else if (v.is_array() && !v.empty() && v.size() <= 4)
    for (const auto& x : v) {
      if (!x.is_number()) f.fail("value", "expected 1 to 4 numbers, got " + v.dump());
      values.push_back(x.get<float>());
    }
  else f.fail("value", "expected a number or 2 to 4 numbers, got " + v.dump());
  CornerAttribute out{name, static_cast<int>(values.size()), false, {}};
  out.words.reserve(mesh.triangles.size() * 3 * values.size());
  for (std::size_t c = 0; c < mesh.triangles.size() * 3; ++c)
    for (float x : values) out.words.push_back(std::bit_cast<std::uint32_t>(x));
  return out;
}

}  // namespace

void applyAttributeRules(const nlohmann::json& rules, const std::string& where, TriangleMesh& mesh) {
  if (!rules.is_object()) throw InputError(where + " field 'attributes'", "expected an object of name: rule");
  for (const auto& [name, rule] : rules.items()) {
    JsonFields f(rule, where + " attribute '" + name + "'");
    if (!rule.is_object()) f.fail("rule", "expected an object with one of project, by_normal or value");
    f.allowOnly({"project", "by_normal", "otherwise", "value"});
    const int kinds = int(f.has("project")) + int(f.has("by_normal")) + int(f.has("value"));
    if (kinds != 1) f.fail("rule", "give exactly one of project, by_normal or value");
    if (f.has("otherwise") && !f.has("by_normal")) f.fail("otherwise", "only by_normal takes 'otherwise'");
    CornerAttribute a = f.has("project") ? project(f, mesh, name) : f.has("by_normal") ? byNormal(f, mesh, name) : constant(f, mesh, name);
    std::erase_if(mesh.attributes, [&](const CornerAttribute& old) { return old.name == name; });
    mesh.attributes.push_back(std::move(a));
  }
}

}  // namespace openfab::world
