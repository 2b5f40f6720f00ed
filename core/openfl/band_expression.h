#pragma once
// The expressions a distance band's thresholds are written in
// (distance_band.h): trees of {"const": x}, {"uniform": name} and
// {"op": neg|abs|add|sub|mul|div|min|max, "args": [...]}, built by the
// compiler, which folds constants, and evaluated when uniforms are bound.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace openfab::openfl::band {

nlohmann::json constant(double v);

// `op` of `args`, folded when they are all constants. Null when an
// argument is null or the expression would exceed 2 KB of JSON text, so
// that code like `a = a + a;` repeated cannot grow it exponentially.
nlohmann::json apply(const std::string& op, std::vector<nlohmann::json> args);

// The value of `e`; nullopt when a uniform has no value or an op is
// unknown. IEEE arithmetic: a division by zero gives infinity.
std::optional<double> evaluate(const nlohmann::json& e,
                               const std::function<std::optional<double>(const std::string&)>& uniform);

}  // namespace openfab::openfl::band
