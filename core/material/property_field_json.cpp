#include "core/material/property_field_json.h"

#include <stdexcept>

#include "core/common/error.h"
#include "core/world/json_fields.h"

namespace openfab::material {
namespace {

using world::JsonFields;

glm::dvec3 vec3(const JsonFields& f, const std::string& key) {
  const std::vector<double> v = f.numbers(key, 3, 3);
  return {v[0], v[1], v[2]};
}

double nonNegative(const JsonFields& f, const std::string& key) {
  const double v = f.number(key, 0.0);
  if (v < 0) f.fail(key, "must be >= 0");
  return v;
}

Transition readTransition(const JsonFields& owner) {
  if (!owner.has("transition")) return Transition::linear();
  const nlohmann::json& t = owner.at("transition");
  if (t.is_string()) {
    const std::string name = t.get<std::string>();
    if (name == "linear") return Transition::linear();
    if (name == "smoothstep") return Transition::smoothstep();
    if (name == "exponential") return Transition::exponential(4);
    owner.fail("transition", "unknown transition '" + name + "' (known: linear, smoothstep, exponential, curve)");
  }
  const JsonFields f(t, owner.where() + ": transition");
  f.allowOnly({"type", "sharpness", "points"});
  const std::string type = f.string("type");
  try {
    if (type == "exponential") {
      f.allowOnly({"type", "sharpness"});
      return Transition::exponential(f.number("sharpness", 4.0));
    }
    if (type == "curve") {
      f.allowOnly({"type", "points"});
      const nlohmann::json& pts = f.at("points");
      if (!pts.is_array()) f.fail("points", "expected an array of [t, share] pairs");
      std::vector<std::pair<double, double>> points;
      for (const auto& p : pts) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
          f.fail("points", "expected [t, share] pairs of numbers, got " + p.dump());
        points.emplace_back(p[0].get<double>(), p[1].get<double>());
      }
      return Transition::curve(std::move(points));
    }
  } catch (const std::invalid_argument& e) {
    f.fail(type == "curve" ? "points" : "sharpness", e.what());
  }
  f.fail("type", "unknown transition '" + type + "' (known: linear, smoothstep, exponential, curve)");
}

ControlFeature readFeature(const JsonFields& f) {
  ControlFeature c;
  const std::string type = f.string("type");
  if (type == "point") {
    f.allowOnly({"type", "at", "coreRadius", "boundaryRadius", "transition"});
    c.kind = ControlFeature::Kind::Point;
    c.origin = vec3(f, "at");
  } else if (type == "axis" || type == "plane") {
    const char* dir = type == "axis" ? "direction" : "normal";
    f.allowOnly({"type", "point", dir, "coreRadius", "boundaryRadius", "transition"});
    c.kind = type == "axis" ? ControlFeature::Kind::Axis : ControlFeature::Kind::Plane;
    c.origin = vec3(f, "point");
    c.vector = vec3(f, dir);
    if (c.vector == glm::dvec3(0)) f.fail(dir, "must not be the zero vector");
  } else if (type == "segment") {
    f.allowOnly({"type", "from", "to", "coreRadius", "boundaryRadius", "transition"});
    c.kind = ControlFeature::Kind::Segment;
    c.origin = vec3(f, "from");
    c.vector = vec3(f, "to");
  } else {
    f.fail("type", "unknown feature type '" + type + "' (known: point, axis, plane, segment)");
  }
  c.coreRadius = nonNegative(f, "coreRadius");
  c.boundaryRadius = nonNegative(f, "boundaryRadius");
  c.transition = readTransition(f);
  return c;
}

}  // namespace

PropertyField fromJson(const nlohmann::json& json, const std::string& where) {
  const JsonFields f(json, where);
  f.allowOnly({"property", "soft", "hard", "features"});
  PropertyField field;
  field.property = f.string("property", field.property);
  field.soft = f.number("soft");
  field.hard = f.number("hard");
  if (!(field.soft < field.hard)) f.fail("hard", "must be greater than 'soft' (paper: y_soft < y_hard)");
  if (f.has("features")) {
    const nlohmann::json& list = f.at("features");
    if (!list.is_array()) f.fail("features", "expected an array of control features");
    for (std::size_t i = 0; i < list.size(); ++i)
      field.features.push_back(readFeature(JsonFields(list[i], where + ": features[" + std::to_string(i) + "]")));
  }
  return field;
}

}  // namespace openfab::material
