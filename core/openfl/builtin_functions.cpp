#include "core/openfl/builtin_functions.h"

#include <array>

namespace openfab::openfl {
namespace {

// Pattern letters: G = genType (float, float2..4), I = genIType,
// U = genUType, B = bool vector (2..4), M = square float matrix, all
// occurrences of one letter in an overload being the same type;
// f = float, i = int, b = bool, 3 = float3. Result first, then '=', then
// the parameters.
struct Overload {
  std::string_view name;
  std::string_view pattern;
};

constexpr Overload kOverloads[] = {
    {"radians", "G=G"}, {"degrees", "G=G"}, {"sin", "G=G"}, {"cos", "G=G"}, {"tan", "G=G"},
    {"asin", "G=G"}, {"acos", "G=G"}, {"atan", "G=G"}, {"atan", "G=GG"}, {"sinh", "G=G"},
    {"cosh", "G=G"}, {"tanh", "G=G"}, {"asinh", "G=G"}, {"acosh", "G=G"}, {"atanh", "G=G"},
    {"pow", "G=GG"}, {"exp", "G=G"}, {"log", "G=G"}, {"exp2", "G=G"}, {"log2", "G=G"},
    {"sqrt", "G=G"}, {"inversesqrt", "G=G"},
    {"abs", "G=G"}, {"abs", "I=I"}, {"sign", "G=G"}, {"sign", "I=I"},
    {"floor", "G=G"}, {"ceil", "G=G"}, {"trunc", "G=G"}, {"round", "G=G"}, {"roundEven", "G=G"},
    {"fract", "G=G"}, {"mod", "G=GG"}, {"mod", "G=Gf"},
    {"min", "G=GG"}, {"min", "G=Gf"}, {"min", "I=II"}, {"min", "I=Ii"}, {"min", "U=UU"},
    {"max", "G=GG"}, {"max", "G=Gf"}, {"max", "I=II"}, {"max", "I=Ii"}, {"max", "U=UU"},
    {"clamp", "G=GGG"}, {"clamp", "G=Gff"}, {"clamp", "I=III"}, {"clamp", "I=Iii"}, {"clamp", "U=UUU"},
    {"mix", "G=GGG"}, {"mix", "G=GGf"}, {"step", "G=GG"}, {"step", "G=fG"},
    {"smoothstep", "G=GGG"}, {"smoothstep", "G=ffG"}, {"isnan", "B=G"}, {"isinf", "B=G"},
    {"length", "f=G"}, {"distance", "f=GG"}, {"dot", "f=GG"}, {"cross", "3=33"}, {"normalize", "G=G"},
    {"faceforward", "G=GGG"}, {"reflect", "G=GG"}, {"refract", "G=GGf"},
    {"transpose", "M=M"}, {"determinant", "f=M"}, {"inverse", "M=M"}, {"outerProduct", "M=GG"},
    {"matrixCompMult", "M=MM"},
    {"lessThan", "B=GG"}, {"lessThanEqual", "B=GG"}, {"greaterThan", "B=GG"},
    {"greaterThanEqual", "B=GG"}, {"equal", "B=GG"}, {"notEqual", "B=GG"},
    {"lessThan", "B=II"}, {"greaterThan", "B=II"}, {"equal", "B=II"}, {"notEqual", "B=II"},
    {"any", "b=B"}, {"all", "b=B"}, {"not", "B=B"},
    {"floatBitsToInt", "I=G"}, {"floatBitsToUint", "U=G"}, {"intBitsToFloat", "G=I"},
    {"uintBitsToFloat", "G=U"}, {"fma", "G=GGG"}, {"ldexp", "G=GI"}, {"bitCount", "I=I"},
};

// The concrete type a generic letter stands for once bound to `size`.
std::optional<Type> letterType(char letter, int size) {
  switch (letter) {
    case 'G': return Type::vector(ScalarKind::Float, size);
    case 'I': return Type::vector(ScalarKind::Int, size);
    case 'U': return Type::vector(ScalarKind::Uint, size);
    case 'B': return size >= 2 ? std::optional(Type::vector(ScalarKind::Bool, size)) : std::nullopt;
    case 'M': return size >= 2 ? std::optional(Type::matrix(size)) : std::nullopt;
    case 'f': return Type::scalar(ScalarKind::Float);
    case 'i': return Type::scalar(ScalarKind::Int);
    case 'b': return Type::scalar(ScalarKind::Bool);
    case '3': return Type::vector(ScalarKind::Float, 3);
    default: return std::nullopt;
  }
}

bool isGeneric(char letter) { return letter == 'G' || letter == 'I' || letter == 'U' || letter == 'B' || letter == 'M'; }

// The one size all generic letters of an overload take: from the first
// argument in a generic position (the argument that GLSL's genType binds).
int genericSize(std::string_view params, const std::vector<Type>& args) {
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (isGeneric(params[i]) && args[i].isNumeric()) return args[i].rows();
  }
  return 1;
}

// Outer products bind M from the vector argument's size; no other
// overload mixes a matrix result with vector parameters.
std::optional<BuiltinMatch> tryOverload(const Overload& o, const std::vector<Type>& args, bool exact) {
  std::string_view params = o.pattern.substr(2);
  if (params.size() != args.size()) return std::nullopt;
  int size = genericSize(params, args);
  BuiltinMatch match;
  for (std::size_t i = 0; i < params.size(); ++i) {
    std::optional<Type> want = letterType(params[i], size);
    if (!want) return std::nullopt;
    if (params[i] == 'M' && args[i].isVector()) want = Type::vector(ScalarKind::Float, size);
    if (o.pattern[0] == 'M' && params[i] == 'G') want = Type::vector(ScalarKind::Float, size);
    bool ok = exact ? args[i] == *want : implicitlyConvertible(args[i], *want) && !(args[i].isScalar() && want->isVector());
    if (!ok) return std::nullopt;
    match.parameters.push_back(*want);
  }
  std::optional<Type> result = letterType(o.pattern[0], size);
  if (!result) return std::nullopt;
  match.result = *result;
  return match;
}

}  // namespace

bool isBuiltinFunction(std::string_view name) {
  for (const Overload& o : kOverloads)
    if (o.name == name) return true;
  return false;
}

std::optional<BuiltinMatch> matchBuiltin(std::string_view name, const std::vector<Type>& arguments) {
  for (bool exact : {true, false}) {
    for (const Overload& o : kOverloads) {
      if (o.name != name) continue;
      if (auto m = tryOverload(o, arguments, exact)) return m;
    }
  }
  return std::nullopt;
}

}  // namespace openfab::openfl
