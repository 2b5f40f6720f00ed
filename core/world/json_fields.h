#pragma once
// Typed access to the fields of a JSON object with error messages that name
// the field ("printer.resolution_dpi: expected 2 numbers"). Every reader of
// a JSON file format in OpenFab goes through this, so messages stay uniform.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace openfab::world {

class JsonFields {
 public:
  // `where` names the file and the object ("world.fab: object 'bunny'").
  JsonFields(const nlohmann::json& object, std::string where);

  bool has(const std::string& key) const;
  const nlohmann::json& at(const std::string& key) const;  // required
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key) const;
  int integer(const std::string& key, int fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, std::size_t minCount, std::size_t maxCount) const;
  // Fails on keys not in `known`: a misspelt key must not be ignored.
  void allowOnly(std::initializer_list<const char*> known) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& object_;
  std::string where_;
};

// Reads a number array [a, b, ...] held in `value` (used for nested fields).
std::vector<double> numberArray(const nlohmann::json& value, const JsonFields& owner, const std::string& key);

}  // namespace openfab::world
