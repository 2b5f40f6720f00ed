#include <gtest/gtest.h>

#include <cstring>

#include "core/common/error.h"
#include "core/openfl/compiler.h"
#include "core/openfl/uniform_binder.h"

namespace openfab::openfl {
namespace {

const char* const kSource = R"(fablet B {
  @uniform { float2 border; float depth; Material white; int count; float w[2]; ImageTexture2D fg; }
  @Volume() { MaterialComposition mc; mc.Set(white, depth + w[1] + float(count) + border.x); return mc; } })";

std::optional<int> slotOf(const std::string& name) {
  if (name == "VeroWhite") return 3;
  return std::nullopt;
}

class UniformBinder : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    CompileOptions options;
    options.generateSpirv = false;
    reflection_ = new nlohmann::json(compileFablet(kSource, "b.ofl", options).reflection);
  }
  static void TearDownTestSuite() { delete reflection_; }
  static nlohmann::json values() {
    return {{"border", {0.25, 0.5}}, {"depth", 2.0}, {"white", "VeroWhite"}, {"count", -4}, {"w", {1.0, 7.5}}};
  }
  static std::string errorFor(const nlohmann::json& v) {
    try {
      packUniforms(*reflection_, v, slotOf);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  static nlohmann::json* reflection_;
};
nlohmann::json* UniformBinder::reflection_ = nullptr;

template <class T>
T at(const std::vector<std::uint8_t>& bytes, std::size_t offset) {
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof v);
  return v;
}

TEST_F(UniformBinder, PacksAtTheStd140Offsets) {
  std::vector<std::uint8_t> bytes = packUniforms(*reflection_, values(), slotOf);
  ASSERT_EQ(bytes.size(), (*reflection_)["uniform_buffer_size"].get<std::size_t>());
  EXPECT_EQ(at<float>(bytes, 0), 0.25f);
  EXPECT_EQ(at<float>(bytes, 4), 0.5f);
  EXPECT_EQ(at<float>(bytes, 8), 2.0f);
  EXPECT_EQ(at<std::uint32_t>(bytes, 12), 3u);
  EXPECT_EQ(at<std::int32_t>(bytes, 16), -4);
  EXPECT_EQ(at<float>(bytes, 32), 1.0f);  // arrays start 16-aligned, elements 16 apart
  EXPECT_EQ(at<float>(bytes, 48), 7.5f);
}

TEST_F(UniformBinder, UnboundUniformIsReported) {
  nlohmann::json v = values();
  v.erase("depth");
  EXPECT_EQ(errorFor(v), "fablet B, uniform 'depth': is not bound; give it a value in the object's fablet binding");
}

TEST_F(UniformBinder, UnknownUniformIsReported) {
  nlohmann::json v = values();
  v["colour"] = 1;
  EXPECT_EQ(errorFor(v), "fablet B, uniform 'colour': the fablet has no such (non-texture) uniform");
}

TEST_F(UniformBinder, WrongShapesAndMaterialsAreReported) {
  nlohmann::json v = values();
  v["border"] = {1.0};
  EXPECT_EQ(errorFor(v), "fablet B, uniform 'border': expects float2 (2 numbers), got [1.0]");
  v = values();
  v["white"] = "Unobtainium";
  EXPECT_EQ(errorFor(v), "fablet B, uniform 'white': 'Unobtainium' is not a material of the printer");
  v = values();
  v["count"] = 1.5;
  EXPECT_EQ(errorFor(v), "fablet B, uniform 'count': expects an integer, got 1.5");
}

}  // namespace
}  // namespace openfab::openfl
