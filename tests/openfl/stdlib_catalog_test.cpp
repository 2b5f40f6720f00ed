#include <unistd.h>

#include <filesystem>
#include <fstream>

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
}

TEST(StdlibCatalog, FingerprintFollowsEveryLibraryFileAndNothingElse) {
  // A copy of the library: the same fingerprint; an edit to any file of
  // it, or a new file, changes it (fablets compiled against the old
  // library must miss the cache); a file outside openfl/ does not.
  const auto dir = std::filesystem::temp_directory_path() / ("openfab-stdlib-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::copy(defaultShaderDir(), dir, std::filesystem::copy_options::recursive);
  const std::uint32_t original = stdlibFingerprint(defaultShaderDir());
  EXPECT_EQ(stdlibFingerprint(dir), original);
  std::ofstream(dir / "README.md", std::ios::app) << "\nnot part of the library\n";
  EXPECT_EQ(stdlibFingerprint(dir), original);
  std::ofstream(dir / "openfl" / "noise.glsl", std::ios::app) << "\n// edited\n";
  const std::uint32_t edited = stdlibFingerprint(dir);
  EXPECT_NE(edited, original);
  std::ofstream(dir / "openfl" / "extra.glsl") << "float ofl_extra(float x) { return x; }\n";
  EXPECT_NE(stdlibFingerprint(dir), edited);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace openfab::openfl
