#include "core/world/json_fields.h"

#include <cmath>

#include "core/common/error.h"

namespace openfab::world {

JsonFields::JsonFields(const nlohmann::json& object, std::string where)
    : object_(object), where_(std::move(where)) {
  if (!object_.is_object()) throw InputError(where_, "expected a JSON object, got " + std::string(object_.type_name()));
}

void JsonFields::fail(const std::string& key, const std::string& problem) const {
  throw InputError(where_, "field '" + key + "': " + problem);
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key) && !object_.at(key).is_null(); }

const nlohmann::json& JsonFields::at(const std::string& key) const {
  if (!has(key)) fail(key, "is required");
  return object_.at(key);
}

double JsonFields::number(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number()) fail(key, std::string("expected a number, got ") + v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite");
  return d;
}

double JsonFields::number(const std::string& key, double fallback) const { return has(key) ? number(key) : fallback; }

int JsonFields::integer(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number_integer()) fail(key, std::string("expected an integer, got ") + v.dump());
  const auto i = v.get<long long>();
  if (i < -(1LL << 31) || i >= (1LL << 31)) fail(key, "integer out of range");
  return static_cast<int>(i);
}

int JsonFields::integer(const std::string& key, int fallback) const { return has(key) ? integer(key) : fallback; }

bool JsonFields::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, std::string("expected true or false, got ") + v.dump());
  return v.get<bool>();
}

std::string JsonFields::string(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, std::string("expected a string, got ") + v.type_name());
  return v.get<std::string>();
}

std::string JsonFields::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::vector<double> JsonFields::numbers(const std::string& key, std::size_t minCount, std::size_t maxCount) const {
  std::vector<double> out = numberArray(at(key), *this, key);
  if (out.size() < minCount || out.size() > maxCount)
    fail(key, minCount == maxCount ? "expected " + std::to_string(minCount) + " numbers"
                                   : "expected " + std::to_string(minCount) + " to " + std::to_string(maxCount) +
                                         " numbers");
  return out;
}

void JsonFields::allowOnly(std::initializer_list<const char*> known) const {
  for (const auto& [key, value] : object_.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      fail(key, "unknown field (known: " + list + ")");
    }
  }
}

std::vector<double> numberArray(const nlohmann::json& value, const JsonFields& owner, const std::string& key) {
  if (!value.is_array()) owner.fail(key, std::string("expected an array of numbers, got ") + value.type_name());
  std::vector<double> out;
  for (const auto& e : value) {
    if (!e.is_number() || !std::isfinite(e.get<double>())) owner.fail(key, "expected only finite numbers, got " + e.dump());
    out.push_back(e.get<double>());
  }
  return out;
}

}  // namespace openfab::world
