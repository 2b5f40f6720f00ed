// The OpenFL standard library on the Vulkan device (lavapipe in CI) equals
// the C++ reference in core/gpu/reference within 1e-5.
#include <functional>
#include <random>
#include <string>

#include <glm/gtc/packing.hpp>
#include <gtest/gtest.h>

#include "core/gpu/reference/feature_field.h"
#include "core/gpu/reference/math.h"
#include "core/gpu/reference/noise.h"
#include "core/gpu/reference/ramp.h"
#include "tests/gpu/gpu_harness.h"

namespace openfab::gpu {
namespace {

namespace ref = reference;
constexpr float kTolerance = 1e-5f;

void expectMatches(const std::string& body, const std::function<glm::vec4(glm::vec4)>& expected, float range,
                   std::size_t count = 4096) {
  const auto points = test::samplePoints(count, range);
  const auto gpu = test::evaluate(body, points);
  ASSERT_EQ(gpu.size(), points.size());
  int failures = 0;
  for (std::size_t i = 0; i < points.size() && failures < 5; ++i) {
    const glm::vec4 want = expected(points[i]);
    for (int c = 0; c < 4; ++c) {
      if (std::abs(gpu[i][c] - want[c]) <= kTolerance) continue;
      ++failures;
      ADD_FAILURE() << "point " << i << " (" << points[i].x << ", " << points[i].y << ", " << points[i].z << ", "
                    << points[i].w << ") component " << c << ": gpu " << gpu[i][c] << " reference " << want[c];
    }
  }
}

TEST(StdlibEquivalence, PerlinAndSimplex) {
  expectMatches("result = vec4(ofl_perlin(p.xyz), ofl_perlin(p.xy), ofl_simplex(p.xyz), ofl_simplex(p.zw));",
                [](glm::vec4 p) {
                  return glm::vec4(ref::perlin(glm::vec3(p)), ref::perlin(glm::vec2(p)), ref::simplex(glm::vec3(p)),
                                   ref::simplex(glm::vec2(p.z, p.w)));
                },
                20.0f);
}

TEST(StdlibEquivalence, FractalSums) {
  expectMatches(
      "result = vec4(ofl_fbm(p.xyz, 3, 2.0, 0.5), ofl_fbm(p.yz, 5, 1.9, 0.6),"
      " ofl_turbulence(p.xyz, 4, 2.1, 0.5), ofl_turbulence(p.xw, 3, 2.0, 0.45));",
      [](glm::vec4 p) {
        return glm::vec4(ref::fbm(glm::vec3(p), 3, 2.0f, 0.5f), ref::fbm(glm::vec2(p.y, p.z), 5, 1.9f, 0.6f),
                         ref::turbulence(glm::vec3(p), 4, 2.1f, 0.5f),
                         ref::turbulence(glm::vec2(p.x, p.w), 3, 2.0f, 0.45f));
      },
      8.0f);
}

TEST(StdlibEquivalence, Worley) {
  expectMatches("result = vec4(ofl_worley(p.xyz), ofl_worley(p.yw));",
                [](glm::vec4 p) {
                  return glm::vec4(ref::worley(glm::vec3(p)), ref::worley(glm::vec2(p.y, p.w)));
                },
                10.0f);
}

TEST(StdlibEquivalence, MathHelpers) {
  expectMatches(
      "result = vec4(ofl_smootherstep(-1.0, 2.0, p.x), ofl_gain(ofl_saturate(p.y), 0.3),"
      " ofl_bias(ofl_saturate(p.z), 0.7), ofl_luminance(p.xyz) + ofl_remap(p.w, -1.0, 1.0, 3.0, 5.0));",
      [](glm::vec4 p) {
        return glm::vec4(ref::smootherstep(-1.0f, 2.0f, p.x), ref::gain(ref::saturate(p.y), 0.3f),
                         ref::bias(ref::saturate(p.z), 0.7f),
                         ref::luminance(glm::vec3(p)) + ref::remap(p.w, -1.0f, 1.0f, 3.0f, 5.0f));
      },
      1.5f);
}

TEST(StdlibEquivalence, Ramps) {
  // Five stops, one repeated position (a jump), padded to 16 on the GPU.
  const float positions[] = {-0.8f, -0.2f, 0.1f, 0.1f, 0.7f};
  const float values[] = {0.0f, 1.0f, 0.25f, 0.75f, -0.5f};
  const glm::vec4 colors[] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 1, 0, 0}, {0.2f, 0.4f, 0.6f, 0.8f}};
  const std::string setup = R"(
    float pos[OFL_RAMP_MAX_STOPS]; float val[OFL_RAMP_MAX_STOPS]; vec4 col[OFL_RAMP_MAX_STOPS];
    for (int i = 0; i < OFL_RAMP_MAX_STOPS; ++i) { pos[i] = 1.0 / 0.0; val[i] = 1.0 / 0.0; col[i] = vec4(1.0 / 0.0); }
    pos[0] = -0.8; pos[1] = -0.2; pos[2] = 0.1; pos[3] = 0.1; pos[4] = 0.7;
    val[0] = 0.0; val[1] = 1.0; val[2] = 0.25; val[3] = 0.75; val[4] = -0.5;
    col[0] = vec4(1, 0, 0, 1); col[1] = vec4(0, 1, 0, 1); col[2] = vec4(0, 0, 1, 0.5);
    col[3] = vec4(1, 1, 0, 0); col[4] = vec4(0.2, 0.4, 0.6, 0.8);
  )";
  for (auto mode : {ref::RampInterpolation::Step, ref::RampInterpolation::Linear, ref::RampInterpolation::Smooth}) {
    SCOPED_TRACE(int(mode));
    const std::string m = std::to_string(int(mode));
    expectMatches(setup + "result = vec4(ofl_value_ramp(p.x, pos, val, 5, " + m +
                      "), ofl_color_ramp(p.y, pos, col, 5, " + m + ").yzw);",
                  [&](glm::vec4 p) {
                    glm::vec4 c = ref::colorRamp(p.y, positions, colors, mode);
                    return glm::vec4(ref::valueRamp(p.x, positions, values, mode), c.y, c.z, c.w);
                  },
                  1.0f);
  }
  expectMatches("result = vec4(ofl_ramp_linear(p.x, -0.5, 0.5), ofl_ramp_smooth(p.y, 0.2, 0.9),"
                " ofl_ramp_linear(p.z, 0.3, 0.3), ofl_linearstep(0.0, 1.0, p.w));",
                [](glm::vec4 p) {
                  return glm::vec4(ref::rampLinear(p.x, -0.5f, 0.5f), ref::rampSmooth(p.y, 0.2f, 0.9f),
                                   ref::rampLinear(p.z, 0.3f, 0.3f), ref::linearstep(0.0f, 1.0f, p.w));
                },
                1.0f);
}

TEST(StdlibEquivalence, FeatureFields) {
  const ref::Feature features[] = {
      {ref::FeatureKind::Point, {0.5f, -0.5f, 1.0f}, {}, 0.5f, 1.5f, ref::Transition::Exponential},
      {ref::FeatureKind::Axis, {0, 0, 0}, {0, 1, 1}, 0.2f, 1.0f, ref::Transition::Linear},
      {ref::FeatureKind::Plane, {0, 0, -1}, {0, 0, 2}, 0.0f, 2.0f, ref::Transition::Smoothstep},
      {ref::FeatureKind::Segment, {-1, -1, 0}, {1, 0.5f, 0.5f}, 0.3f, 0.7f, ref::Transition::Exponential},
  };
  const std::string setup = R"(
    OflFeature f[OFL_MAX_FEATURES];
    f[0] = OflFeature(OFL_FEATURE_POINT, vec3(0.5, -0.5, 1.0), vec3(0.0), 0.5, 1.5, OFL_TRANSITION_EXPONENTIAL);
    f[1] = OflFeature(OFL_FEATURE_AXIS, vec3(0.0), vec3(0, 1, 1), 0.2, 1.0, OFL_TRANSITION_LINEAR);
    f[2] = OflFeature(OFL_FEATURE_PLANE, vec3(0, 0, -1), vec3(0, 0, 2), 0.0, 2.0, OFL_TRANSITION_SMOOTHSTEP);
    f[3] = OflFeature(OFL_FEATURE_SEGMENT, vec3(-1, -1, 0), vec3(1, 0.5, 0.5), 0.3, 0.7, OFL_TRANSITION_EXPONENTIAL);
  )";
  expectMatches(setup + "result = vec4(ofl_feature_influence(f[0], p.xyz), ofl_feature_influence(f[1], p.xyz),"
                        " ofl_feature_influence(f[3], p.xyz), ofl_feature_composition(f, 4, p.xyz));",
                [&](glm::vec4 p) {
                  glm::vec3 q(p);
                  return glm::vec4(ref::featureInfluence(features[0], q), ref::featureInfluence(features[1], q),
                                   ref::featureInfluence(features[3], q), ref::featureComposition(features, q));
                },
                3.0f);
  expectMatches(setup + "result = vec4(ofl_feature_distance(f[0], p.xyz), ofl_feature_distance(f[1], p.xyz),"
                        " ofl_feature_distance(f[2], p.xyz), ofl_feature_distance(f[3], p.xyz));",
                [&](glm::vec4 p) {
                  glm::vec3 q(p);
                  return glm::vec4(ref::featureDistance(features[0], q), ref::featureDistance(features[1], q),
                                   ref::featureDistance(features[2], q), ref::featureDistance(features[3], q));
                },
                3.0f);
}

TEST(StdlibEquivalence, VoxelCoordinatesAreExact) {
  // Indices and sizes travel as float bit patterns through the vec4 harness.
  const glm::uvec3 sizes[] = {{1000, 37, 9}, {7, 3, 200000}, {1, 1, 1u << 22}, {4096, 1024, 1}, {333, 1, 12345}};
  std::vector<glm::vec4> inputs;
  std::vector<glm::uvec3> want;
  std::mt19937 rng(3);
  for (glm::uvec3 s : sizes) {
    const std::uint32_t count = s.x * s.y * s.z;
    for (int i = 0; i < 2000; ++i) {
      std::uint32_t index = i < 4 ? (count - 1 - std::uint32_t(i)) : std::uint32_t(i < 8 ? i : rng() % count);
      inputs.emplace_back(glm::uintBitsToFloat(index), glm::uintBitsToFloat(s.x), glm::uintBitsToFloat(s.y), 0.0f);
      want.emplace_back(index % s.x, index / s.x % s.y, index / s.x / s.y);
    }
  }
  const auto gpu = test::evaluate(
      "uvec3 c = ofl_voxel_coordinate(floatBitsToUint(p.x), uvec3(floatBitsToUint(p.y), floatBitsToUint(p.z), 1u));"
      "result = uintBitsToFloat(uvec4(c, 0u));",
      inputs);
  int failures = 0;
  for (std::size_t i = 0; i < want.size() && failures < 5; ++i) {
    const glm::uvec3 got(glm::floatBitsToUint(gpu[i].x), glm::floatBitsToUint(gpu[i].y), glm::floatBitsToUint(gpu[i].z));
    if (got != want[i]) {
      ++failures;
      ADD_FAILURE() << "index " << glm::floatBitsToUint(inputs[i].x) << ": gpu " << got.x << "," << got.y << ","
                    << got.z << " want " << want[i].x << "," << want[i].y << "," << want[i].z;
    }
  }
}

}  // namespace
}  // namespace openfab::gpu
