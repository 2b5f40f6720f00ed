// Whole-compiler tests on valid fablets: SPIR-V comes out validated, the
// GLSL maps back to the fablet, reflection describes the kernels.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/openfl/compiler.h"
#include "core/openfl/diagnostics.h"
#include "core/openfl/spirv_compiler.h"
#include "tests/openfl/sample_source.h"

namespace openfab::openfl {
namespace {

// The fablet line that GLSL text at `pos` comes from, following the last
// `#line N 1` before it.
unsigned fabletLineAt(const std::string& glsl, std::size_t pos) {
  std::size_t directive = glsl.rfind("#line ", pos);
  if (directive == std::string::npos) return 0;
  std::size_t numberEnd = glsl.find(' ', directive + 6);
  if (glsl.compare(numberEnd, 3, " 1\n") != 0) return 0;  // generated code
  unsigned line = static_cast<unsigned>(std::stoul(glsl.substr(directive + 6, numberEnd - directive - 6)));
  std::size_t firstLine = glsl.find('\n', directive) + 1;
  return line + static_cast<unsigned>(std::count(glsl.begin() + static_cast<long>(firstLine), glsl.begin() + static_cast<long>(pos), '\n'));
}

const nlohmann::json* findNamed(const nlohmann::json& list, const std::string& name) {
  for (const auto& entry : list)
    if (entry.at("name") == name) return &entry;
  return nullptr;
}

TEST(Compile, MagicPostcardAsPrintedGivesValidSurfaceAndVolumeKernels) {
  CompiledFablet c = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl");
  EXPECT_EQ(c.name, "MagicPostcard");
  ASSERT_TRUE(c.surface && c.volume);
  EXPECT_EQ(validateSpirv(c.surface->spirv), "");
  EXPECT_EQ(validateSpirv(c.volume->spirv), "");
  EXPECT_EQ(c.surface->spirv.at(0), 0x07230203u);  // SPIR-V magic

  const nlohmann::json& r = c.reflection;
  EXPECT_EQ(r["materials"], nlohmann::json::array({"white", "black"}));
  EXPECT_TRUE(r["uses_distance"]);
  EXPECT_TRUE(r["uses_nearest"]);
  // std140: float2 at 0, floats at 8 and 12, texture descriptors 16-aligned.
  EXPECT_EQ((*findNamed(r["uniforms"], "border"))["offset"], 0);
  EXPECT_EQ((*findNamed(r["uniforms"], "textureDepth"))["offset"], 8);
  EXPECT_EQ((*findNamed(r["uniforms"], "fg"))["offset"], 16);
  EXPECT_EQ((*findNamed(r["uniforms"], "white"))["offset"], 80);
  // The thesis' rule: volume `uv` reads surface output `uvOut`, which
  // copies the mesh attribute `uv` (surface_copies_test.cpp).
  const nlohmann::json* uv = findNamed(r["volume"]["nearest"], "uv");
  ASSERT_TRUE(uv);
  EXPECT_EQ((*uv)["copied_by"], "uvOut");
  EXPECT_EQ((*uv)["offset_words"], 4);  // after nearest point and signed distance
  // 7 words (point, distance, uv), padded to two whole uvec4 texels.
  EXPECT_EQ(r["volume"]["nearest_stride_words"], 8);
  // Inputs (per element and the texture texels) are read as texels,
  // outputs written to storage.
  for (const char* phase : {"surface", "volume"})
    for (const auto& b : r[phase]["bindings"])
      EXPECT_EQ(b["kind"], b["role"] == "items" || b["role"] == "nearest" || b["role"] == "texels" ? "texel"
                           : b["role"] == "uniforms"                                               ? "uniform"
                                                                                                   : "storage")
          << phase << " " << b["role"];
  EXPECT_TRUE(r["surface"]["requires_subgroup_quad"]);
}

TEST(Compile, GeneratedGlslMapsStatementsToFabletLines) {
  std::string source = "fablet F {\n@Volume() {\n  MaterialComposition mc;\n\n  return mc;\n}\n}\n";
  CompiledFablet c = compileFablet(source, "f.ofl");
  const std::string& glsl = c.volume->glsl;
  std::size_t decl = glsl.find("OflkComposition u_mc = oflk_compositionEmpty();");
  ASSERT_NE(decl, std::string::npos) << glsl;
  EXPECT_EQ(fabletLineAt(glsl, decl), 3u) << glsl;
  EXPECT_EQ(fabletLineAt(glsl, glsl.find("return u_mc;")), 5u) << glsl;
  EXPECT_EQ(fabletLineAt(glsl, glsl.find("void main()")), 0u) << glsl;
}

TEST(Compile, EveryLoopSpendsTheLoopBudget) {
  std::string source = R"(fablet F { @uniform { Material m; }
    @Volume() {
      float s = 0;
      for (int i = 0; i < 10; i++) { s += 1; }
      while (s > 0) { s -= 1; }
      do { s += 2; } while (s < 5);
      MaterialComposition mc; mc.Set(m, s); return mc;
    } })";
  CompileOptions options;
  options.loopLimit = 1234;
  CompiledFablet c = compileFablet(source, "loops.ofl", options);
  const std::string& glsl = c.volume->glsl;
  std::size_t guards = 0;
  for (std::size_t at = glsl.find("if (oflk_loopBudgetExceeded()) break;"); at != std::string::npos;
       at = glsl.find("if (oflk_loopBudgetExceeded()) break;", at + 1))
    ++guards;
  EXPECT_EQ(guards, 3u);
  EXPECT_NE(glsl.find("const uint OFLK_LOOP_LIMIT = 1234u;"), std::string::npos);
  EXPECT_EQ(c.reflection["loop_limit"]["default"], 1234);
}

TEST(Compile, StandardLibraryFunctionsAreCallable) {
  CompiledFablet c = compileFablet(readSample("Marble.ofl"), "Marble.ofl");
  ASSERT_TRUE(c.volume);
  EXPECT_FALSE(c.surface);
  EXPECT_NE(c.volume->glsl.find("ofl_turbulence(("), std::string::npos);
  EXPECT_EQ(validateSpirv(c.volume->spirv), "");
  EXPECT_FALSE(c.reflection["uses_distance"]);
  EXPECT_EQ(c.reflection["volume"]["nearest_stride_words"], 0);
}

TEST(Compile, HelpersStructsArraysAndOutParameters) {
  std::string source = R"(fablet F {
    @uniform { Material a; Material b; float weights[3]; float3x3 frame; }
    struct Layer { float depth; float3 tint; };
    const float HALF = 0.5;
    void split(float x, out float lo, out float hi) { lo = min(x, HALF); hi = max(x - HALF, 0.0); }
    Layer layer(float d) { return Layer(d, float3(1, 0, 0)); }
    @Volume(@varying { VolumeAttributes attr }) {
      float lo; float hi;
      split(attr.voxelCenter.x, lo, hi);
      Layer l = layer(lo);
      float3 q = frame * attr.voxelCenter;
      float w = weights[0] + weights[2] * q.y + l.tint.r;
      MaterialComposition mc;
      mc.Add(a, w > 0.5 ? hi : lo);
      mc.Add(b, 1.0);
      mc.Normalize();
      return mc;
    } })";
  CompiledFablet c = compileFablet(source, "helpers.ofl");
  EXPECT_EQ(validateSpirv(c.volume->spirv), "");
  const nlohmann::json* weights = findNamed(c.reflection["uniforms"], "weights");
  ASSERT_TRUE(weights);
  EXPECT_EQ((*weights)["array_stride"], 16);  // std140 rounds array elements to vec4
  const nlohmann::json* frame = findNamed(c.reflection["uniforms"], "frame");
  EXPECT_EQ((*frame)["offset"], 64);  // materials at 0 and 4, weights 16..64
  EXPECT_EQ((*frame)["matrix_stride"], 16);
}

TEST(Compile, IntervalSurfaceKernelOrTheReasonItIsUnavailable) {
  CompiledFablet postcard = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl");
  ASSERT_TRUE(postcard.intervalSurface);
  EXPECT_EQ(validateSpirv(postcard.intervalSurface->spirv), "");
  EXPECT_TRUE(postcard.reflection["interval_surface_unavailable"].is_null());

  CompiledFablet bumpy = compileFablet(
      "fablet Bumpy {\n@Surface(@varying { SurfaceAttributes attr }) { return attr.n * perlin(attr.position); } }", "bumpy.ofl");
  ASSERT_TRUE(bumpy.surface);
  EXPECT_FALSE(bumpy.intervalSurface);
  EXPECT_TRUE(bumpy.reflection["interval_surface"].is_null());
  EXPECT_EQ(bumpy.reflection["interval_surface_unavailable"], "perlin() at 2:65");
}

TEST(Compile, ContentHashDependsOnSourceAndOptions) {
  CompileOptions a;
  CompileOptions b;
  b.loopLimit = 7;
  std::string source = "fablet F { @Volume() { MaterialComposition mc; return mc; } }";
  EXPECT_EQ(fabletContentHash(source, a), fabletContentHash(source, a));
  EXPECT_NE(fabletContentHash(source, a), fabletContentHash(source, b));
  EXPECT_NE(fabletContentHash(source, a), fabletContentHash(source + " ", a));
  EXPECT_EQ(fabletContentHash(source, a).size(), 16u);
}

}  // namespace
}  // namespace openfab::openfl
