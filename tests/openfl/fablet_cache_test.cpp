#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.h"
#include "core/openfl/fablet_cache.h"

namespace openfab::openfl {
namespace {

const char* const kSource = "fablet C { @uniform { Material m; }\n@Volume() { MaterialComposition mc; mc.Set(m, 1); return mc; } }";

class FabletCache : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("openfl-cache-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_;
};

TEST_F(FabletCache, StoresAndLoadsTheSameModules) {
  CompiledFablet compiled = compileFablet(kSource, "c.ofl");
  std::filesystem::path entry = storeInCache(compiled, root_);
  EXPECT_EQ(entry.filename(), compiled.contentHash);
  CompiledFablet loaded = loadCachedFablet(entry);
  EXPECT_EQ(loaded.name, "C");
  ASSERT_TRUE(loaded.volume);
  EXPECT_FALSE(loaded.surface);
  EXPECT_EQ(loaded.volume->spirv, compiled.volume->spirv);
  EXPECT_EQ(loaded.volume->glsl, compiled.volume->glsl);
  EXPECT_EQ(loaded.reflection, compiled.reflection);
}

TEST_F(FabletCache, CompileCachedReusesAnEntry) {
  CompiledFablet first = compileCached(kSource, "c.ofl", root_);
  std::filesystem::path spv = root_ / first.contentHash / "volume.spv";
  ASSERT_TRUE(std::filesystem::exists(spv));
  auto stamp = std::filesystem::last_write_time(spv);
  CompiledFablet second = compileCached(kSource, "c.ofl", root_);
  EXPECT_EQ(std::filesystem::last_write_time(spv), stamp);  // loaded, not rewritten
  EXPECT_EQ(second.volume->spirv, first.volume->spirv);
}

TEST_F(FabletCache, CorruptModuleIsAnInputErrorNamingTheFile) {
  std::filesystem::path entry = storeInCache(compileFablet(kSource, "c.ofl"), root_);
  {
    std::ofstream truncate(entry / "volume.spv", std::ios::binary | std::ios::trunc);
    truncate << "not spir-v at all";
  }
  try {
    loadCachedFablet(entry);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (entry / "volume.spv").string());
    EXPECT_NE(e.problem().find("truncated SPIR-V"), std::string::npos);
  }
}

}  // namespace
}  // namespace openfab::openfl
