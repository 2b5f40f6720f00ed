// Surface outputs that copy a @Surface input (surface_copies.h): a
// @nearest volume varying fed by one reads the input's mesh attribute
// instead, and reflection says so. Anything that could make the output
// differ from the input at some point keeps it a surface output.
#include <gtest/gtest.h>

#include "core/openfl/compiler.h"
#include "tests/openfl/sample_source.h"

namespace openfab::openfl {
namespace {

using nlohmann::json;

// The reflection of volume varying `name`.
json nearestOf(const std::string& source, const std::string& name) {
  CompileOptions options;
  options.generateSpirv = false;
  const CompiledFablet c = compileFablet(source, "copies.ofl", options);
  for (const json& v : c.reflection.at("volume").at("nearest"))
    if (v.at("name") == name) return v;
  ADD_FAILURE() << "no nearest varying " << name;
  return {};
}

// @Surface with input uv and output uvOut, whose body is `body`; @Volume
// reads uv.
std::string fablet(const std::string& body) {
  return "fablet F {\n  @uniform { Material a; float k; }\n"
         "  @Surface(@varying { SurfaceAttributes attr, float2 uv, out float2 uvOut }) {\n" + body +
         "\n    return float3(0.0);\n  }\n"
         "  @Volume(@varying { VolumeAttributes attr, @nearest float2 uv }) {\n"
         "    MaterialComposition mc;\n    mc.Set(a, uv.x);\n    return mc;\n  }\n}\n";
}

bool isCopy(const std::string& body) {
  const json v = nearestOf(fablet(body), "uv");
  if (v.at("source") == "surface_output") {
    EXPECT_EQ(v.at("from"), "uvOut");
    EXPECT_FALSE(v.contains("copied_by"));
    return false;
  }
  EXPECT_EQ(v.at("from"), "uv");
  EXPECT_EQ(v.at("copied_by"), "uvOut");
  return true;
}

TEST(SurfaceCopies, MagicPostcardsOutputsReadTheirMeshAttributes) {
  const std::string postcard = readSample("MagicPostcard.ofl");
  for (const auto& [name, output] : {std::pair{"uv", "uvOut"}, std::pair{"face", "faceOut"}}) {
    const json v = nearestOf(postcard, name);
    EXPECT_EQ(v.at("source"), "mesh_attribute") << name;
    EXPECT_EQ(v.at("from"), name);
    EXPECT_EQ(v.at("copied_by"), output);
  }
}

TEST(SurfaceCopies, APlainCopyBeforeAnyReturnIsOne) {
  EXPECT_TRUE(isCopy("    uvOut = uv;"));
  EXPECT_TRUE(isCopy("    float s = k * 2.0;\n    uvOut = uv;\n    if (s > 1.0) return attr.n * s;"));
  // The input may change once it has been copied.
  EXPECT_TRUE(isCopy("    uvOut = uv;\n    uv = uv * 2.0;"));
}

TEST(SurfaceCopies, AnythingThatCanMakeTheOutputDifferIsNotACopy) {
  EXPECT_FALSE(isCopy("    uvOut = uv * 1.0;"));
  EXPECT_FALSE(isCopy("    uvOut = attr.uv;"));
  EXPECT_FALSE(isCopy("    uvOut = uv;\n    uvOut.x += k;"));
  EXPECT_FALSE(isCopy("    uvOut = uv;\n    if (k > 1.0) uvOut = float2(0.0);"));
  EXPECT_FALSE(isCopy("    if (k > 1.0) uvOut = uv; else uvOut = uv;"));
  EXPECT_FALSE(isCopy("    uv = uv * 2.0;\n    uvOut = uv;"));
  EXPECT_FALSE(isCopy("    float2 w = uv;\n    uvOut = w;"));
  // A point that returns first never writes the output.
  EXPECT_FALSE(isCopy("    if (k > 1.0) return float3(0.0);\n    uvOut = uv;"));
  EXPECT_FALSE(isCopy("    for (int i = 0; i < 2; ++i) { if (k > 1.0) return float3(0.0); }\n    uvOut = uv;"));
  // Never written: the output keeps its default, not the input.
  EXPECT_FALSE(isCopy("    float s = k;"));
}

}  // namespace
}  // namespace openfab::openfl
