#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/material/property_field_json.h"

namespace openfab::material {
namespace {

using nlohmann::json;

TEST(PropertyFieldJson, ReadsEveryFeatureAndTransition) {
  const json j = json::parse(R"({
    "soft": 7.79e5, "hard": 2.31e8,
    "features": [
      {"type": "point", "at": [1, 2, 3], "coreRadius": 1, "boundaryRadius": 2},
      {"type": "axis", "point": [0, 0, 0], "direction": [0, 0, 1], "transition": "smoothstep"},
      {"type": "plane", "point": [0, 0, 0], "normal": [1, 0, 0],
       "transition": {"type": "exponential", "sharpness": 3}},
      {"type": "segment", "from": [0, 0, 0], "to": [5, 0, 0],
       "transition": {"type": "curve", "points": [[0, 1], [1, 0]]}}]})");
  const PropertyField f = fromJson(j, "test");
  ASSERT_EQ(f.features.size(), 4u);
  EXPECT_EQ(f.soft, 7.79e5);
  EXPECT_EQ(f.features[0].origin, glm::dvec3(1, 2, 3));
  EXPECT_EQ(f.features[0].boundaryRadius, 2);
  EXPECT_EQ(f.features[1].transition.kind(), Transition::Kind::Smoothstep);
  EXPECT_EQ(f.features[2].transition.kind(), Transition::Kind::Exponential);
  EXPECT_EQ(f.features[3].kind, ControlFeature::Kind::Segment);
  EXPECT_EQ(f.features[3].vector, glm::dvec3(5, 0, 0));
  EXPECT_EQ(f.value({1, 2, 3}), 2.31e8);  // inside the point's core
}

std::string errorOf(const std::string& text) {
  try {
    fromJson(json::parse(text), "world.fab: object 'bar' field");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PropertyFieldJson, ErrorsNameTheFeatureAndField) {
  EXPECT_NE(errorOf(R"({"soft": 1, "hard": 2, "features": [{"type": "point", "at": [0,0,0]},
             {"type": "point", "at": [0,0,0], "coreRadius": -1}]})")
                .find("features[1]: field 'coreRadius': must be >= 0"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"soft": 1, "hard": 2, "features": [{"type": "cone"}]})").find("unknown feature type 'cone'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"soft": 3, "hard": 2})").find("field 'hard'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"soft": 1, "hard": 2, "features": [{"type": "axis", "point": [0,0,0],
             "direction": [0,0,0]}]})").find("field 'direction': must not be the zero vector"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"soft": 1, "hard": 2, "features": [{"type": "plane", "point": [0,0,0],
             "normal": [0,0,1], "transition": {"type": "curve", "points": [[0, 1], [0.5, 1], [0.4, 0]]}}]})")
                .find("transition: field 'points'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"soft": 1, "hard": 2, "colour": "red"})").find("unknown field"), std::string::npos);
}

}  // namespace
}  // namespace openfab::material
