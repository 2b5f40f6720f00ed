#include <gtest/gtest.h>

#include "core/openfl/spirv_compiler.h"
#include "core/openfl/stdlib_catalog.h"

namespace openfab::openfl {
namespace {

TEST(StdlibCatalog, OffersPublicFunctionsWithOpenflTypes) {
  StdlibCatalog catalog;
  catalog.addSource(
      "float ofl_wave(vec3 p, int n) { return 0.0; }\n"
      "float oflp_private(float x) { return x; }\n"
      "OflMixture ofl_mixture_empty() { OflMixture m; return m; }\n"
      "void ofl_split(float x, out float a) { a = x; }\n"
      "struct S { float a; };\n"
      "vec2 ofl_wave(vec2 p) { if (p.x > 0.0) { return p; } return -p; }\n");
  std::vector<const StdlibFunction*> wave = catalog.named("wave");
  ASSERT_EQ(wave.size(), 2u);
  EXPECT_EQ(wave[0]->glsl, "ofl_wave");
  EXPECT_EQ(wave[0]->result, Type::scalar(ScalarKind::Float));
  ASSERT_EQ(wave[0]->parameters.size(), 2u);
  EXPECT_EQ(wave[0]->parameters[1], Type::scalar(ScalarKind::Int));
  EXPECT_EQ(wave[1]->result, Type::vector(ScalarKind::Float, 2));
  EXPECT_TRUE(catalog.named("private").empty());
  EXPECT_TRUE(catalog.named("mixture_empty").empty());  // library struct type
  EXPECT_TRUE(catalog.named("split").empty());          // out parameter
}

TEST(StdlibCatalog, ReadsTheRepositoryLibraryIncludingMacroMadeFunctions) {
  StdlibCatalog catalog = StdlibCatalog::scan(defaultShaderDir());
  EXPECT_EQ(catalog.named("perlin").size(), 2u);      // vec3 and vec2
  EXPECT_EQ(catalog.named("turbulence").size(), 2u);  // defined by a macro
  EXPECT_FALSE(catalog.named("feature_transition").empty());
  EXPECT_NE(catalog.fingerprint(), 0u);
}

}  // namespace
}  // namespace openfab::openfl
