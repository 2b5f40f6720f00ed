// Fablets that must not compile, each with the message and the location
// the user is shown. Every case runs through the whole compiler.
#include <gtest/gtest.h>

#include "core/openfl/compiler.h"
#include "core/openfl/diagnostics.h"

namespace openfab::openfl {
namespace {

struct Case {
  const char* name;
  const char* source;
  const char* message;  // expected substring of the first error
  unsigned line;
  const char* anchor;  // the caret points at the first occurrence of this text on `line`
};

unsigned columnOf(const char* source, unsigned line, const char* anchor) {
  std::string text = source;
  std::size_t start = 0;
  for (unsigned l = 1; l < line; ++l) start = text.find('\n', start) + 1;
  std::string lineText = text.substr(start, text.find('\n', start) - start);
  return static_cast<unsigned>(lineText.find(anchor) + 1);
}

// A volume phase wrapper keeps the cases short: line 2 is the body.
#define VOLUME(body) "fablet F { @uniform { Material m; float k; ImageTexture2D tex; }\n@Volume(@varying { VolumeAttributes attr }) { " body " } }"
#define SURFACE(body) "fablet F { @uniform { Material m; float k; ImageTexture2D tex; }\n@Surface(@varying { SurfaceAttributes attr, float2 uv }) { " body " } }"

const Case kCases[] = {
    {"UndefinedName", VOLUME("MaterialComposition mc; mc.Set(m, q); return mc;"), "undefined name 'q'", 2, "q)"},
    {"UndeclaredMaterial", VOLUME("MaterialComposition mc; mc.Set(red, 1); return mc;"),
     "undeclared material 'red'; declare it as 'Material red;' in @uniform", 2, "red"},
    {"UndefinedFunction", VOLUME("float x = noisy(1.0); MaterialComposition mc; return mc;"), "undefined function 'noisy'", 2, "noisy"},
    {"UnknownType", VOLUME("colour c; MaterialComposition mc; return mc;"), "unknown type 'colour'", 2, "colour"},
    {"TypeMismatchInitializer", VOLUME("float3 v = 1.0; float x = v; MaterialComposition mc; return mc;"),
     "cannot convert float3 to float in the initializer of 'x'", 2, "v; Material"},
    {"TypeMismatchOperator", VOLUME("float3 a; float2 b; float3 c = a + b; MaterialComposition mc; return mc;"),
     "operator '+' cannot be applied to float3 and float2", 2, "+"},
    {"DistanceInSurface", SURFACE("return attr.n * distance(attr.position);"),
     "distance() is only available in @Volume", 2, "distance"},
    {"HelperWithDistanceInSurface",
     "fablet F { float d(float3 p) { return distance(p); }\n@Surface(@varying { SurfaceAttributes attr }) { return attr.n * d(attr.position); } }",
     "'d' calls distance(), which is only available in @Volume", 2, "d(attr"},
    {"CompositionInSurface", SURFACE("MaterialComposition mc; return attr.n;"),
     "MaterialComposition is only available in @Volume", 2, "mc"},
    {"WrongVolumeReturnType", VOLUME("return 1.0;"), "cannot convert float to MaterialComposition in the return value of @Volume", 2, "1.0"},
    {"WrongSurfaceReturnType", SURFACE("return uv;"), "cannot convert float2 to float3 in the return value of @Surface", 2, "uv;"},
    {"WrongHelperReturnType", "fablet F { float f() { return float2(1, 2); }\n@Volume() { MaterialComposition mc; return mc; } }",
     "cannot convert float2 to float in the return value of function 'f'", 1, "float2(1"},
    {"MissingReturn", VOLUME("MaterialComposition mc;"), "@Volume must return a MaterialComposition on every path", 2, "@Volume"},
    {"AssignToUniform", VOLUME("k = 2.0; MaterialComposition mc; return mc;"),
     "cannot assign to uniform 'k'; uniforms are read-only inside a fablet", 2, "= 2.0"},
    {"AssignToConstant", "fablet F { const int N = 3;\n@Volume() { N = 4; MaterialComposition mc; return mc; } }",
     "cannot assign to constant 'N'", 2, "= 4"},
    {"UniformWithInitializer", "fablet F { @uniform { float k = 1.0; }\n@Volume() { MaterialComposition mc; return mc; } }",
     "uniform 'k' cannot have an initializer; its value is bound by the fab world", 1, "1.0"},
    {"NonBoolCondition", VOLUME("MaterialComposition mc; if (k) { mc.Set(m, 1); } return mc;"),
     "the if condition must be a bool, found float", 2, "k)"},
    {"UnknownMethod", VOLUME("MaterialComposition mc; mc.Mix(m, 1); return mc;"),
     "MaterialComposition has no method 'Mix' (methods: Set, Add, Scale, Normalize, Get)", 2, "Mix"},
    {"WrongMethodArguments", VOLUME("float x = tex.Sample1(1.0); MaterialComposition mc; return mc;"),
     "ImageTexture2D.Sample1 does not take (float)", 2, "Sample1"},
    {"UnknownAttribute", VOLUME("float3 p = attr.position; MaterialComposition mc; return mc;"),
     "VolumeAttributes has no attribute 'position' (it has voxelCenter, voxelSize, voxelIndex)", 2, "position"},
    {"VolumeVaryingWithoutNearest", "fablet F {\n@Volume(@varying { float2 uv }) { MaterialComposition mc; return mc; } }",
     "@Volume varying 'uv' must be @nearest", 2, "uv"},
    {"NearestTypeMismatch",
     "fablet F { @Surface(@varying { float2 uv, out float3 uvOut }) { uvOut = float3(uv, 0); return 0; }\n"
     "@Volume(@varying { @nearest float2 uv }) { MaterialComposition mc; return mc; } }",
     "@nearest varying 'uv' is float2 but surface output 'uvOut' is float3", 2, "uv }"},
    {"BreakOutsideLoop", VOLUME("break; MaterialComposition mc; return mc;"), "'break' outside of a loop", 2, "break"},
    {"Recursion", "fablet F { float f(float x) { return f(x); }\n@Volume() { MaterialComposition mc; return mc; } }",
     "'f' calls itself; OpenFL, like GLSL, has no recursion", 1, "f(x)"},
    {"NoPhases", "fablet F { const int N = 1; }", "fablet 'F' has neither a @Surface nor a @Volume phase", 1, "F"},
    {"SyntaxError", VOLUME("float x = ; MaterialComposition mc; return mc;"), "expected an expression, found ';'", 2, "; Mat"},
    {"IndexOutOfRange", VOLUME("float3 v; float x = v[3]; MaterialComposition mc; return mc;"),
     "index 3 is out of range for float3", 2, "3]"},
    {"TextureLocal", VOLUME("ImageTexture2D t; MaterialComposition mc; return mc;"),
     "'t': textures cannot be local variables; declare them in @uniform", 2, "t;"},
};

class NegativeCompile : public ::testing::TestWithParam<Case> {};

TEST_P(NegativeCompile, ReportsMessageAndLocation) {
  const Case& c = GetParam();
  CompileOptions options;
  options.generateSpirv = false;
  try {
    compileFablet(c.source, "bad.ofl", options);
    FAIL() << "compiled: " << c.source;
  } catch (const CompileError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const Diagnostic& first = e.diagnostics().front();
    EXPECT_NE(first.message.find(c.message), std::string::npos) << first.message;
    EXPECT_EQ(first.range.begin.line, c.line) << e.what();
    unsigned column = columnOf(c.source, c.line, c.anchor);
    ASSERT_GT(column, 0u) << "anchor not on the line";
    EXPECT_EQ(first.range.begin.column, column) << e.what();
    EXPECT_EQ(e.where(), "bad.ofl:" + std::to_string(c.line) + ":" + std::to_string(column));
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, NegativeCompile, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(NegativeCompile, ReportsSeveralErrorsWithCaretLines) {
  CompileOptions options;
  options.generateSpirv = false;
  try {
    compileFablet("fablet F {\n@Volume() {\n  float a = b;\n  float c = d;\n  MaterialComposition mc; return mc;\n} }", "two.ofl", options);
    FAIL();
  } catch (const CompileError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    std::string text = e.what();
    EXPECT_NE(text.find("two.ofl:3:13: error: undefined name 'b'\n  float a = b;\n            ^\n"), std::string::npos) << text;
    EXPECT_NE(text.find("two.ofl:4:13: error: undefined name 'd'\n  float c = d;\n            ^"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace openfab::openfl
