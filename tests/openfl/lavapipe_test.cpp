// Compiled fablets executed by the GPU runtime (lavapipe in CI): volume
// mixtures against a C++ evaluation of the same functions, a runaway loop
// reported instead of hanging, and the interval surface bounding
// MagicPostcard's displacement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/glm.hpp>

#include "core/common/error.h"
#include "core/gpu/device.h"
#include "core/gpu/reference/noise.h"
#include "core/openfl/compiler.h"
#include "core/openfl/kernel_status.h"
#include "tests/openfl/sample_source.h"

namespace openfab::openfl {
namespace {

gpu::Device& device() {
  static gpu::Device d;
  return d;
}

std::shared_ptr<const gpu::ComputePipeline> pipelineFor(const CompiledModule& module, const nlohmann::json& stage) {
  gpu::PipelineDescription description;
  description.spirv = module.spirv;
  for (const auto& b : stage["bindings"])
    description.bindings.push_back(gpu::bindingKindNamed(b["kind"].get<std::string>()));
  description.pushConstantBytes = stage["push_constant_bytes"].get<std::uint32_t>();
  return device().pipeline(description);
}

// The buffers of one dispatch, by reflection role.
struct Dispatch {
  const nlohmann::json& stage;
  std::vector<gpu::Buffer> buffers;
  std::vector<gpu::BufferBinding> bindings;

  Dispatch(const nlohmann::json& s, std::size_t elements, const std::vector<std::uint8_t>& uniforms) : stage(s) {
    for (const auto& b : stage["bindings"]) {
      std::uint32_t words = b.value("element_words", 0u);
      std::size_t bytes = words ? words * 4 * elements : b["role"] == "uniforms" ? uniforms.size() : 64;
      buffers.push_back(device().createBuffer(bytes));
    }
    for (std::size_t i = 0; i < buffers.size(); ++i) {
      const auto& b = stage["bindings"][i];
      bindings.push_back({static_cast<std::uint32_t>(i), &buffers[i], b.value("element_words", 0u) * 4});
      if (b["role"] == "uniforms") std::memcpy(buffers[i].bytes().data(), uniforms.data(), uniforms.size());
      if (b["role"] == "status") buffers[i].as<std::uint32_t>()[1] = ~0u;
    }
  }
  gpu::Buffer& role(const std::string& name) {
    for (std::size_t i = 0; i < buffers.size(); ++i)
      if (stage["bindings"][i]["role"] == name) return buffers[i];
    throw std::out_of_range(name);
  }
};

void putFloat(std::vector<std::uint8_t>& bytes, std::size_t offset, float v) { std::memcpy(bytes.data() + offset, &v, 4); }
void putUint(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t v) { std::memcpy(bytes.data() + offset, &v, 4); }

std::uint32_t offsetOf(const nlohmann::json& reflection, const std::string& uniform) {
  for (const auto& u : reflection["uniforms"])
    if (u["name"] == uniform) return u["offset"].get<std::uint32_t>();
  throw std::out_of_range(uniform);
}

// Volume push constants after the dispatch header: padding, origin, voxel size.
std::vector<std::byte> volumePush(glm::vec3 origin, glm::vec3 size) {
  std::vector<std::byte> push(abi::kVolumePushBytes - gpu::kDispatchHeaderBytes);
  float values[8] = {origin.x, origin.y, origin.z, 0, size.x, size.y, size.z, 0};
  std::memcpy(push.data() + abi::kVolumeOriginOffset - gpu::kDispatchHeaderBytes, values, sizeof values);
  return push;
}

TEST(Lavapipe, MarbleMixturesMatchTheCppReference) {
  CompiledFablet marble = compileFablet(readSample("Marble.ofl"), "Marble.ofl");
  const nlohmann::json& r = marble.reflection;
  std::vector<std::uint8_t> uniforms(r["uniform_buffer_size"].get<std::size_t>());
  putUint(uniforms, offsetOf(r, "light"), 3);
  putUint(uniforms, offsetOf(r, "dark"), 7);
  putFloat(uniforms, offsetOf(r, "scale"), 1.7f);
  putFloat(uniforms, offsetOf(r, "distortion"), 4.0f);
  const int n = 8;
  Dispatch d(r["volume"], n * n * n, uniforms);
  auto indices = d.role("items").as<std::int32_t>();
  for (int i = 0; i < n * n * n; ++i) {
    indices[4 * i] = i % n;
    indices[4 * i + 1] = (i / n) % n;
    indices[4 * i + 2] = i / (n * n);
  }
  glm::vec3 origin(-2.0f, 1.0f, 0.5f), size(0.3f, 0.25f, 0.2f);
  std::vector<std::byte> push = volumePush(origin, size);
  device().dispatch(*pipelineFor(*marble.volume, r["volume"]), d.bindings, n * n * n, push);
  auto out = d.role("output").as<float>();
  // Two Material uniforms: two amounts a voxel, in their order.
  ASSERT_EQ(r["volume"]["mixture_capacity"], 2);
  ASSERT_EQ(r["volume"]["mixture_record_words"], 2);
  ASSERT_EQ(r["materials"], nlohmann::json::parse(R"(["light", "dark"])"));
  float worst = 0;
  for (int i = 0; i < n * n * n; ++i) {
    glm::vec3 p = origin + (glm::vec3(i % n, (i / n) % n, i / (n * n)) + 0.5f) * size;
    float v = 0.5f + 0.5f * std::sin(p.x * 1.7f + 4.0f * gpu::reference::turbulence(p * 1.7f, 3, 2.0f, 0.5f));
    const float light = out[2 * i], dark = out[2 * i + 1];
    worst = std::max({worst, std::abs(light - v), std::abs(dark - (1 - v))});
  }
  EXPECT_LT(worst, 1e-5f);
  EXPECT_EQ(d.role("status").as<std::uint32_t>()[0], 0u);
}

TEST(Lavapipe, RunawayLoopIsReportedNotHung) {
  CompileOptions options;
  options.loopLimit = 1000;
  CompiledFablet f = compileFablet(
      "fablet Spin { @uniform { Material m; }\n"
      "@Volume(@varying { VolumeAttributes attr }) {\n"
      "  float x = attr.voxelCenter.x;\n"
      "  while (x > -1.0) { x += 1.0; }\n"
      "  MaterialComposition mc; mc.Set(m, 1); return mc; } }",
      "spin.ofl", options);
  std::vector<std::uint8_t> uniforms(16);
  Dispatch d(f.reflection["volume"], 64, uniforms);
  std::vector<std::byte> push = volumePush(glm::vec3(0.0f), glm::vec3(1.0f));
  device().dispatch(*pipelineFor(*f.volume, f.reflection["volume"]), d.bindings, 64, push);
  auto status = d.role("status").as<std::uint32_t>();
  EXPECT_EQ(status[0], abi::kStatusLoopBudgetExceeded);
  EXPECT_EQ(status[1], 0u);  // the first element that overran
  try {
    checkKernelStatus(f.name, "@Volume", std::span<const std::uint32_t, 2>(status.data(), 2), options.loopLimit);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "fablet Spin, @Volume, element 0: a loop ran more than 1000 iterations and was stopped "
              "(raise the loop limit if the fablet is meant to loop this much)");
  }
}

TEST(Lavapipe, MagicPostcardFrontFaceTakesTheForegroundTexture) {
  CompiledFablet postcard = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl");
  const nlohmann::json& r = postcard.reflection;
  std::vector<std::uint8_t> uniforms(r["uniform_buffer_size"].get<std::size_t>());
  putFloat(uniforms, offsetOf(r, "textureDepth"), 0.5f);
  putUint(uniforms, offsetOf(r, "white"), 1);
  putUint(uniforms, offsetOf(r, "black"), 2);
  // fg: a 1x1 texture of grey 51/255 = 0.2 (OflTexture2D: base, width, height, levels, wrap).
  std::uint32_t fg = offsetOf(r, "fg");
  for (std::uint32_t k : {1u, 2u, 3u}) putUint(uniforms, fg + 4 * k, 1);
  Dispatch d(r["volume"], 3, uniforms);
  d.role("texels").as<std::uint32_t>()[0] = 0xFF333333u;
  auto nearest = d.role("nearest").as<float>();
  auto nearestInt = d.role("nearest").as<std::int32_t>();
  // voxel 0: front face, 0.3 deep; voxel 1: front, 0.7 deep; voxel 2: back face.
  const float depth[3] = {-0.3f, -0.7f, -0.1f};
  const int face[3] = {0, 0, 1};
  for (int i = 0; i < 3; ++i) {
    nearest[7 * i + 0] = 0.5f;  // nearest point = the voxel centre + depth along x
    nearest[7 * i + 1] = 0.5f;
    nearest[7 * i + 2] = 0.5f - depth[i];
    nearest[7 * i + 3] = depth[i];
    nearest[7 * i + 4] = 0.5f;
    nearest[7 * i + 5] = 0.5f;
    nearestInt[7 * i + 6] = face[i];
  }
  std::vector<std::byte> push = volumePush(glm::vec3(0.0f), glm::vec3(1.0f));
  device().dispatch(*pipelineFor(*postcard.volume, r["volume"]), d.bindings, 3, push);
  // The amounts of its Material uniforms, in their order.
  ASSERT_EQ(r["materials"], nlohmann::json::parse(R"(["white", "black"])"));
  auto out = d.role("output").as<float>();
  auto amount = [&](int voxel, int entry) { return out[2 * voxel + entry]; };
  EXPECT_NEAR(amount(0, 0), 0.2f, 1e-6);  // white = L
  EXPECT_NEAR(amount(0, 1), 0.8f, 1e-6);  // black = 1 - L
  EXPECT_FLOAT_EQ(amount(1, 0), 1.0f);  // below textureDepth: plain white
  EXPECT_EQ(amount(1, 1), 0.0f);
  EXPECT_FLOAT_EQ(amount(2, 0), 1.0f);  // back face: plain white
  EXPECT_EQ(amount(2, 1), 0.0f);
}

TEST(Lavapipe, MagicPostcardSurfaceDisplacesTheBackFaceByTheBackgroundImage) {
  CompiledFablet postcard = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl");
  const nlohmann::json& r = postcard.reflection;
  std::vector<std::uint8_t> uniforms(r["uniform_buffer_size"].get<std::size_t>());
  putFloat(uniforms, offsetOf(r, "border"), 0.1f);
  putFloat(uniforms, offsetOf(r, "border") + 4, 0.1f);
  putFloat(uniforms, offsetOf(r, "maxThickness"), 2.0f);
  // bg: a 1x1 texture of grey 0.36 (92/255), so thickness = sqrt(1 - L) * 2.
  std::uint32_t bg = offsetOf(r, "bg");
  for (std::uint32_t k : {1u, 2u, 3u}) putUint(uniforms, bg + 4 * k, 1);
  Dispatch d(r["surface"], 8, uniforms);
  d.role("texels").as<std::uint32_t>()[0] = 0xFF5C5C5Cu;
  const std::uint32_t stride = r["surface"]["input_stride_words"].get<std::uint32_t>();
  auto in = d.role("items").as<float>();
  auto inInt = d.role("items").as<std::int32_t>();
  // Two 2x2 quads: back-face interior vertices, then front-face vertices.
  for (int v = 0; v < 8; ++v) {
    float* rec = in.data() + stride * v;
    rec[5] = -1.0f;                          // normal (0, 0, -1)
    rec[14] = 0.4f + 0.01f * float(v % 2);   // uv
    rec[15] = 0.4f + 0.01f * float(v / 2 % 2);
    inInt[stride * v + 16] = v < 4 ? 1 : 0;  // BACK, FRONT
  }
  device().dispatch(*pipelineFor(*postcard.surface, r["surface"]), d.bindings, 8);
  auto out = d.role("output").as<float>();
  auto outInt = d.role("output").as<std::int32_t>();
  const float expected = std::sqrt(1.0f - 92.0f / 255.0f) * 2.0f;
  for (int v = 0; v < 8; ++v) {
    const float* rec = out.data() + 6 * v;  // displacement xyz, uvOut, faceOut
    EXPECT_NEAR(rec[2], v < 4 ? -expected : 0.0f, 1e-5) << v;
    EXPECT_EQ(rec[0], 0.0f);
    EXPECT_FLOAT_EQ(rec[3], in[stride * v + 14]);  // uv passed through
    EXPECT_EQ(outInt[6 * v + 5], v < 4 ? 1 : 0);   // face passed through
  }
}

TEST(Lavapipe, IntervalSurfaceBoundsTheBackFaceDisplacement) {
  CompiledFablet postcard = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl");
  ASSERT_TRUE(postcard.intervalSurface);
  const nlohmann::json& r = postcard.reflection;
  std::vector<std::uint8_t> uniforms(r["uniform_buffer_size"].get<std::size_t>());
  putFloat(uniforms, offsetOf(r, "border"), 0.1f);
  putFloat(uniforms, offsetOf(r, "border") + 4, 0.1f);
  putFloat(uniforms, offsetOf(r, "maxThickness"), 2.0f);
  Dispatch d(r["interval_surface"], 3, uniforms);
  const std::uint32_t stride = r["surface"]["input_stride_words"].get<std::uint32_t>();
  auto in = d.role("items").as<float>();
  auto inInt = d.role("items").as<std::int32_t>();
  // Patches: 0 back face interior, 1 front face, 2 spanning back and side faces.
  const float uvLo[3] = {0.4f, 0.4f, 0.05f}, uvHi[3] = {0.6f, 0.6f, 0.3f};
  const int faceLo[3] = {1, 0, 1}, faceHi[3] = {1, 0, 2};
  for (int p = 0; p < 3; ++p) {
    float* lo = in.data() + 2 * stride * p;
    float* hi = lo + stride;
    lo[5] = hi[5] = -1.0f;  // normal (0, 0, -1)
    lo[14] = lo[15] = uvLo[p];
    hi[14] = hi[15] = uvHi[p];
    inInt[2 * stride * p + 16] = faceLo[p];
    inInt[2 * stride * p + stride + 16] = faceHi[p];
  }
  device().dispatch(*pipelineFor(*postcard.intervalSurface, r["interval_surface"]), d.bindings, 3);
  auto out = d.role("output").as<float>();
  // Back face interior: thickness sqrt(1 - L) * 2 with L in [0, 1].
  EXPECT_FLOAT_EQ(out[2], -2.0f);
  EXPECT_FLOAT_EQ(out[5], 0.0f);
  // Front face: no displacement at all.
  for (int k = 0; k < 6; ++k) EXPECT_EQ(out[6 + k], 0.0f);
  // Mixed patch: the union of the border, texture and no-displacement cases.
  EXPECT_FLOAT_EQ(out[12 + 2], -2.0f);
  EXPECT_FLOAT_EQ(out[12 + 5], 0.0f);
  EXPECT_EQ(out[12 + 0], 0.0f);
}

}  // namespace
}  // namespace openfab::openfl
