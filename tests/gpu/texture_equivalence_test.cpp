// Texture sampling of the OpenFL standard library on the Vulkan device
// equals core/gpu/reference/texture.h within 1e-5, over both wrap modes,
// odd sizes and every mip level.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/gpu/reference/texture.h"
#include "core/gpu/texture_pyramid.h"
#include "tests/gpu/gpu_harness.h"
#include "tests/gpu/texture_bounds_fixture.h"

namespace openfab::gpu {
namespace {

namespace ref = reference;

std::vector<std::uint32_t> randomTexels(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> texels(count);
  for (auto& t : texels) t = rng();
  return texels;
}

struct Textures {
  TexturePyramid flat = buildTexturePyramid("flat", 13, 7, 1, randomTexels(13 * 7, 1));
  TexturePyramid volume = buildTexturePyramid("volume", 5, 4, 3, randomTexels(5 * 4 * 3, 2));
  std::vector<std::uint32_t> texels;
  Textures() {
    texels = flat.texels;
    texels.insert(texels.end(), volume.texels.begin(), volume.texels.end());
  }
  ref::Texture flatView(ref::Wrap wrap) const {
    return {texels, 0, flat.width, flat.height, 1, flat.levels, wrap};
  }
  ref::Texture volumeView(ref::Wrap wrap) const {
    return {texels, std::uint32_t(flat.texels.size()), volume.width, volume.height, volume.depth, volume.levels, wrap};
  }
  std::string glsl(ref::Wrap wrap) const {
    const std::string w = std::to_string(std::uint32_t(wrap)) + "u";
    return "OflTexture2D t2 = OflTexture2D(0u, 13u, 7u, " + std::to_string(flat.levels) + "u, " + w + ");\n" +
           "OflTexture3D t3 = OflTexture3D(" + std::to_string(flat.texels.size()) + "u, 5u, 4u, 3u, " +
           std::to_string(volume.levels) + "u, " + w + ");\n";
  }
};

void expectNear(const std::vector<glm::vec4>& gpu, const std::vector<glm::vec4>& want) {
  ASSERT_EQ(gpu.size(), want.size());
  int failures = 0;
  for (std::size_t i = 0; i < gpu.size() && failures < 5; ++i)
    for (int c = 0; c < 4; ++c)
      if (std::abs(gpu[i][c] - want[i][c]) > 1e-5f) {
        ++failures;
        ADD_FAILURE() << "sample " << i << " component " << c << ": gpu " << gpu[i][c] << " reference " << want[i][c];
      }
}

class TextureEquivalence : public ::testing::TestWithParam<ref::Wrap> {};

TEST_P(TextureEquivalence, BilinearAndLod) {
  const Textures tex;
  const auto points = test::samplePoints(2048, 2.0f);  // uv in [-2, 2]: several repeats
  const std::string body = tex.glsl(GetParam()) +
                           "result = ofl_texture_lod(t2, p.xy, (p.z + 2.0) * 1.2) + "
                           "ofl_texture_bilinear(t2, p.yx, uint(abs(p.w) * 2.0)) * vec4(0.5, 0.25, 2.0, 1.0);";
  const ref::Texture t = tex.flatView(GetParam());
  std::vector<glm::vec4> want;
  for (glm::vec4 p : points)
    want.push_back(ref::textureLod(t, {p.x, p.y}, (p.z + 2.0f) * 1.2f) +
                   ref::textureBilinear(t, {p.y, p.x}, std::uint32_t(std::abs(p.w) * 2.0f)) *
                       glm::vec4(0.5f, 0.25f, 2.0f, 1.0f));
  expectNear(test::evaluate(body, points, tex.texels), want);
}

TEST_P(TextureEquivalence, TrilinearFromDerivatives) {
  const Textures tex;
  const auto points = test::samplePoints(2048, 1.5f);
  const std::string body = tex.glsl(GetParam()) +
                           "result = ofl_texture_trilinear(t2, p.xy, vec2(p.z, p.w) * 0.3, vec2(-p.w, p.z) * 0.1);";
  const ref::Texture t = tex.flatView(GetParam());
  std::vector<glm::vec4> want;
  for (glm::vec4 p : points)
    want.push_back(ref::textureTrilinear(t, {p.x, p.y}, glm::vec2(p.z, p.w) * 0.3f, glm::vec2(-p.w, p.z) * 0.1f));
  expectNear(test::evaluate(body, points, tex.texels), want);
}

TEST_P(TextureEquivalence, Volume) {
  const Textures tex;
  const auto points = test::samplePoints(2048, 1.5f);
  const std::string body = tex.glsl(GetParam()) + "result = ofl_texture_trilinear(t3, p.xyz, uint(abs(p.w) * 2.0));";
  const ref::Texture t = tex.volumeView(GetParam());
  std::vector<glm::vec4> want;
  for (glm::vec4 p : points)
    want.push_back(ref::textureTrilinear(t, glm::vec3(p), std::uint32_t(std::abs(p.w) * 2.0f)));
  expectNear(test::evaluate(body, points, tex.texels), want);
}

TEST_P(TextureEquivalence, IntervalBounds) {
  const test::BoundsFixture fixture(13, 7, GetParam());
  // The box travels as the input vec4; each query's maxLod as a GLSL
  // literal, which both sides read back the same way.
  std::string lods = "float lods[] = float[](";
  std::vector<glm::vec4> inputs, lo, hi;
  for (const auto& q : fixture.queries(500)) {
    const std::string lod = std::to_string(q.maxLod);
    lods += (inputs.empty() ? "" : ", ") + lod;
    inputs.emplace_back(q.uvLo, q.uvHi);
    const ref::ColorRange r = ref::textureBounds(fixture.bounds(), q.uvLo, q.uvHi, std::stof(lod));
    lo.push_back(r.lo);
    hi.push_back(r.hi);
  }
  const std::string setup = lods + ");\nOflTextureBounds2D t = OflTextureBounds2D(" +
                            std::to_string(fixture.minBase()) + "u, " + std::to_string(fixture.maxBase()) +
                            "u, 13u, 7u, " + std::to_string(fixture.levels()) + "u, " +
                            std::to_string(std::uint32_t(GetParam())) +
                            "u);\nvec4 lo; vec4 hi;\n"
                            "ofl_texture_bounds(t, p.xy, p.zw, lods[ofl_dispatch_element()], lo, hi);\n";
  expectNear(test::evaluate(setup + "result = lo;", inputs, fixture.texels()), lo);
  expectNear(test::evaluate(setup + "result = hi;", inputs, fixture.texels()), hi);
}

INSTANTIATE_TEST_SUITE_P(Wraps, TextureEquivalence, ::testing::Values(ref::Wrap::Repeat, ref::Wrap::Clamp),
                         [](const auto& info) { return info.param == ref::Wrap::Repeat ? "Repeat" : "Clamp"; });

}  // namespace
}  // namespace openfab::gpu
