#pragma once
// GLSL's built-in functions as OpenFL sees them: overloads described by
// compact signature patterns and resolved like GLSL does (exact match
// first, then through implicit conversions).
#include <optional>
#include <string_view>
#include <vector>

#include "core/openfl/types.h"

namespace openfab::openfl {

struct BuiltinMatch {
  Type result;
  std::vector<Type> parameters;  // what each argument converts to
};

bool isBuiltinFunction(std::string_view name);
// Null when no overload of `name` accepts `arguments`.
std::optional<BuiltinMatch> matchBuiltin(std::string_view name, const std::vector<Type>& arguments);

}  // namespace openfab::openfl
