#include "core/openfl/band_expression.h"

#include <algorithm>
#include <cmath>

namespace openfab::openfl::band {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxExpressionChars = 2048;

std::optional<double> operate(const std::string& op, const std::vector<double>& v) {
  if (op == "neg" && v.size() == 1) return -v[0];
  if (op == "abs" && v.size() == 1) return std::abs(v[0]);
  if (v.size() != 2) return std::nullopt;
  if (op == "add") return v[0] + v[1];
  if (op == "sub") return v[0] - v[1];
  if (op == "mul") return v[0] * v[1];
  if (op == "div") return v[0] / v[1];
  if (op == "min") return std::min(v[0], v[1]);
  if (op == "max") return std::max(v[0], v[1]);
  return std::nullopt;
}

bool isConstant(const json& e, double v) { return e.contains("const") && e["const"].get<double>() == v; }

json build(const std::string& op, std::vector<json> args) {
  if (std::all_of(args.begin(), args.end(), [](const json& a) { return a.contains("const"); })) {
    std::vector<double> v;
    for (const json& a : args) v.push_back(a["const"].get<double>());
    // A division by zero stays an expression: it is unbounded when bound.
    if (std::optional<double> x = operate(op, v); x && std::isfinite(*x)) return constant(*x);
  }
  if ((op == "add" || op == "sub") && isConstant(args[1], 0)) return args[0];
  if (op == "add" && isConstant(args[0], 0)) return args[1];
  if (op == "sub" && isConstant(args[0], 0)) return apply("neg", {args[1]});
  if ((op == "mul" || op == "div") && isConstant(args[1], 1)) return args[0];
  if (op == "mul" && isConstant(args[0], 1)) return args[1];
  if (op == "neg" && args[0].value("op", "") == "neg") return args[0]["args"][0];
  return {{"op", op}, {"args", std::move(args)}};
}

}  // namespace

json constant(double v) { return {{"const", v}}; }

json apply(const std::string& op, std::vector<json> args) {
  for (const json& a : args)
    if (a.is_null()) return nullptr;
  json e = build(op, std::move(args));
  return e.dump().size() > kMaxExpressionChars ? json(nullptr) : e;
}

std::optional<double> evaluate(const json& e, const std::function<std::optional<double>(const std::string&)>& uniform) {
  if (e.contains("const")) return e["const"].get<double>();
  if (e.contains("uniform")) return uniform(e["uniform"].get<std::string>());
  std::vector<double> v;
  for (const json& a : e.at("args")) {
    std::optional<double> x = evaluate(a, uniform);
    if (!x) return std::nullopt;
    v.push_back(*x);
  }
  return operate(e.at("op").get<std::string>(), v);
}

}  // namespace openfab::openfl::band
