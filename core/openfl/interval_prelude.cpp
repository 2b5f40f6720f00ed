#include "core/openfl/interval_prelude.h"

#include <regex>

namespace openfab::openfl {
namespace {

// Operations written once for every interval type T with value type V
// (float and int intervals alike). GLSL's min/max work component-wise, so
// one text serves every vector size.
const char* const kCommonOps = R"(struct T { V lo; V hi; };
T ik_point(V v) { return T(v, v); }
T ik_hull(T a, T b) { return T(min(a.lo, b.lo), max(a.hi, b.hi)); }
T ik_add(T a, T b) { return T(a.lo + b.lo, a.hi + b.hi); }
T ik_sub(T a, T b) { return T(a.lo - b.hi, a.hi - b.lo); }
T ik_neg(T a) { return T(-a.hi, -a.lo); }
T ik_mul(T a, T b) {
  V p = a.lo * b.lo, q = a.lo * b.hi, r = a.hi * b.lo, s = a.hi * b.hi;
  return T(min(min(p, q), min(r, s)), max(max(p, q), max(r, s)));
}
T ik_abs(T a) { return T(max(max(a.lo, -a.hi), V(0)), max(-a.lo, a.hi)); }
T ik_min(T a, T b) { return T(min(a.lo, b.lo), min(a.hi, b.hi)); }
T ik_max(T a, T b) { return T(max(a.lo, b.lo), max(a.hi, b.hi)); }
T ik_clamp(T x, T lo, T hi) { return ik_min(ik_max(x, lo), hi); }
)";

// Float interval operations.
const char* const kFloatOps = R"(T ik_empty_T() { return T(V(ik_inf()), V(-ik_inf())); }
T ik_full_T() { return T(V(-ik_inf()), V(ik_inf())); }
T ik_div(T a, T b) {
  T q = ik_mul(a, T(1.0 / b.hi, 1.0 / b.lo));
  // A divisor interval holding 0 (lo <= 0 <= hi) makes the quotient unbounded.
  B z = SPANS_ZERO;
  return T(mix(q.lo, V(-ik_inf()), z), mix(q.hi, V(ik_inf()), z));
}
T ik_sqrt(T a) { return T(sqrt(max(a.lo, V(0.0))), sqrt(max(a.hi, V(0.0)))); }
T ik_floor(T a) { return T(floor(a.lo), floor(a.hi)); }
T ik_ceil(T a) { return T(ceil(a.lo), ceil(a.hi)); }
T ik_exp(T a) { return T(exp(a.lo), exp(a.hi)); }
T ik_sin(T a) { return T(V(-1.0), V(1.0)); }
T ik_cos(T a) { return T(V(-1.0), V(1.0)); }
T ik_mix(T a, T b, T t) { return ik_add(a, ik_mul(ik_sub(b, a), t)); }
T ik_square(T a) { T m = ik_abs(a); return T(m.lo * m.lo, m.hi * m.hi); }
)";

// Scalar-only float operations and the comparisons.
const char* const kScalarOps = R"(struct IkB { bool t; bool f; };
IkB ik_bool(bool v) { return IkB(v, !v); }
IkB ik_and(IkB a, IkB b) { return IkB(a.t && b.t, a.f || b.f); }
IkB ik_or(IkB a, IkB b) { return IkB(a.t || b.t, a.f && b.f); }
IkB ik_not(IkB a) { return IkB(a.f, a.t); }
bool ik_certain(IkB c) { return c.t != c.f; }
IkI1 ik_empty_IkI1() { return IkI1(2147483647, -2147483647 - 1); }
IkF1 ik_float(IkI1 a) { return IkF1(float(a.lo), float(a.hi)); }
)";

const char* const kComparisons = R"(IkB ik_lt(S a, S b) { return IkB(a.lo < b.hi, a.hi >= b.lo); }
IkB ik_le(S a, S b) { return IkB(a.lo <= b.hi, a.hi > b.lo); }
IkB ik_gt(S a, S b) { return ik_lt(b, a); }
IkB ik_ge(S a, S b) { return ik_le(b, a); }
IkB ik_eq(S a, S b) {
  bool overlap = a.lo <= b.hi && b.lo <= a.hi;
  bool same = a.lo == a.hi && b.lo == b.hi && a.lo == b.lo;
  return IkB(overlap, !same);
}
IkB ik_ne(S a, S b) { return ik_not(ik_eq(a, b)); }
)";

std::string instantiate(std::string text, const std::string& from, const std::string& to) {
  return std::regex_replace(text, std::regex("\\b" + from + "\\b"), to);
}

}  // namespace

std::string intervalPrelude() {
  std::string s = "float ik_inf() { return uintBitsToFloat(0x7f800000u); }\n";
  static const char* const kValue[] = {"float", "vec2", "vec3", "vec4"};
  static const char* const kBool[] = {"bool", "bvec2", "bvec3", "bvec4"};
  for (int n = 1; n <= 4; ++n) {
    std::string type = "IkF" + std::to_string(n);
    std::string ops = instantiate(std::string(kCommonOps) + kFloatOps, "T", type);
    ops = std::regex_replace(ops, std::regex("ik_empty_T"), "ik_empty_" + type);
    ops = std::regex_replace(ops, std::regex("ik_full_T"), "ik_full_" + type);
    ops = instantiate(ops, "V", kValue[n - 1]);
    ops = instantiate(ops, "B", kBool[n - 1]);
    ops = std::regex_replace(ops, std::regex("SPANS_ZERO"),
                             n == 1 ? "max(b.lo, -b.hi) <= 0.0" : std::string("lessThanEqual(max(b.lo, -b.hi), ") + kValue[n - 1] + "(0.0))");
    s += ops;
  }
  s += instantiate(instantiate(kCommonOps, "T", "IkI1"), "V", "int");
  s += kScalarOps;
  s += instantiate(kComparisons, "S", "IkF1");
  s += instantiate(kComparisons, "S", "IkI1");
  // Vector helpers: splat, components, dot, length.
  for (int n = 2; n <= 4; ++n) {
    std::string t = "IkF" + std::to_string(n), v = kValue[n - 1];
    s += t + " ik_splat" + std::to_string(n) + "(IkF1 a) { return " + t + "(" + v + "(a.lo), " + v + "(a.hi)); }\n";
    s += "IkF1 ik_dot(" + t + " a, " + t + " b) { " + t + " p = ik_mul(a, b); return IkF1(dot(p.lo, " + v +
         "(1.0)), dot(p.hi, " + v + "(1.0))); }\n";
    s += "IkF1 ik_length(" + t + " a) { " + t + " q = ik_square(a); return ik_sqrt(IkF1(dot(q.lo, " + v +
         "(1.0)), dot(q.hi, " + v + "(1.0)))); }\n";
  }
  // Conditional choice: one side when the condition is certain, else both.
  for (const char* t : {"IkF1", "IkF2", "IkF3", "IkF4", "IkI1"})
    s += std::string(t) + " ik_select(IkB c, " + t + " a, " + t + " b) { return ik_certain(c) ? (c.t ? a : b) : ik_hull(a, b); }\n";
  return s;
}

}  // namespace openfab::openfl
