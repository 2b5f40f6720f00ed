// The Vulkan runtime on the test device (lavapipe in CI): chunked
// dispatches across the workgroup-count and storage-range limits, texel
// inputs, push constants and uniforms, the pipeline cache, and its errors.
#include <algorithm>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/gpu/glsl_compiler.h"
#include "core/gpu/gpu_error.h"
#include "tests/gpu/gpu_harness.h"

namespace openfab::gpu {
namespace {

using test::testDevice;

// Writes every element's global index (and a scaled copy) so gaps,
// overlaps and wrong chunk bases all show up.
const char* kIndexKernel = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#define OFL_DISPATCH_PUSH_FIELDS uint salt;
#include "openfl/dispatch.glsl"
layout(std140, binding = 0) uniform Params { uint scale; } params;
layout(std430, binding = 1) writeonly buffer Out { uvec4 outputs[]; };
void main() {
  if (!ofl_dispatch_active()) return;
  uint e = ofl_dispatch_element();
  outputs[ofl_dispatch_local()] = uvec4(e, e * params.scale, ofl_dispatch.salt, ofl_dispatch.count);
}
)";

PipelineDescription indexPipeline(std::uint32_t localSize) {
  PipelineDescription d;
  d.spirv = compileGlslCompute(kIndexKernel, standardShaderDir());
  d.bindings = {BindingKind::Uniform, BindingKind::Storage};
  d.pushConstantBytes = kDispatchHeaderBytes + sizeof(std::uint32_t);
  d.localSize = localSize;
  return d;
}

// Dispatches the index kernel over n elements and checks every output.
void runIndexKernel(std::uint64_t n, std::uint32_t localSize) {
  Device& device = testDevice();
  auto pipeline = device.pipeline(indexPipeline(localSize));
  Buffer params = device.createBuffer(16);
  const std::uint32_t scale = 3;
  std::memcpy(params.bytes().data(), &scale, sizeof scale);
  Buffer out = device.createBuffer(n * sizeof(glm::uvec4));
  const BufferBinding bindings[] = {{0, &params, 0}, {1, &out, sizeof(glm::uvec4)}};
  const std::uint32_t salt = 0xabcdu;
  device.dispatch(*pipeline, bindings, n, std::as_bytes(std::span(&salt, 1)));
  auto results = out.as<const glm::uvec4>();
  std::uint64_t bad = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const glm::uvec4 r = results[i];
    if (r.x != std::uint32_t(i) || r.y != std::uint32_t(i) * scale || r.z != salt || r.w == 0) {
      if (++bad <= 3) ADD_FAILURE() << "element " << i << " holds " << r.x << " " << r.y << " " << r.z;
    }
  }
  EXPECT_EQ(bad, 0u);
}

TEST(Runtime, OpensADeviceWithComputeLimits) {
  const DeviceInfo& info = testDevice().info();
  EXPECT_TRUE(info.usable());
  EXPECT_GE(info.maxComputeWorkGroupCount[0], 65535u);
  EXPECT_GE(info.maxStorageBufferRange, 1u << 27);
}

TEST(Runtime, SmallDispatchWithPartialWorkgroup) { runIndexKernel(1000, 64); }

TEST(Runtime, ChunksPastTheWorkgroupCountLimit) {
  const std::uint32_t localSize = 32;
  runIndexKernel(std::uint64_t(testDevice().info().maxComputeWorkGroupCount[0]) * localSize + 777, localSize);
}

TEST(Runtime, ChunksPastTheStorageBufferRange) {
  const std::uint64_t range = testDevice().info().maxStorageBufferRange;
  if (range > (1ull << 28)) GTEST_SKIP() << "maxStorageBufferRange " << range << " too large to exceed in a test";
  runIndexKernel(range / sizeof(glm::uvec4) + 4321, 256);
}

// Reads each element's input as a texel (a per-chunk view of the input
// buffer) and writes it back transformed.
const char* kTexelKernel = R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "openfl/dispatch.glsl"
layout(binding = 0) uniform usamplerBuffer inputs;
layout(std430, binding = 1) writeonly buffer Out { uvec4 outputs[]; };
void main() {
  if (!ofl_dispatch_active()) return;
  uvec4 t = texelFetch(inputs, int(ofl_dispatch_local()));
  outputs[ofl_dispatch_local()] = uvec4(t.w, t.z, t.y, t.x + ofl_dispatch_element());
}
)";

TEST(Runtime, TexelInputsAreViewedPerChunk) {
  Device& device = testDevice();
  PipelineDescription d;
  d.spirv = compileGlslCompute(kTexelKernel, standardShaderDir());
  d.bindings = {BindingKind::UniformTexel, BindingKind::Storage};
  d.localSize = 256;
  auto pipeline = device.pipeline(d);
  // Past the storage range when it is small enough to exceed, so the views
  // start at chunk offsets.
  const std::uint64_t range = device.info().maxStorageBufferRange;
  const std::uint64_t n = range <= (1ull << 28) ? range / sizeof(glm::uvec4) + 4321 : 100000;
  Buffer in = device.createBuffer(n * sizeof(glm::uvec4));
  Buffer out = device.createBuffer(n * sizeof(glm::uvec4));
  auto inputs = in.as<glm::uvec4>();
  for (std::uint64_t i = 0; i < n; ++i) inputs[i] = glm::uvec4(std::uint32_t(i), 7, std::uint32_t(i) * 3, 0xfeedu);
  const BufferBinding bindings[] = {{0, &in, sizeof(glm::uvec4)}, {1, &out, sizeof(glm::uvec4)}};
  device.dispatch(*pipeline, bindings, n);
  auto results = out.as<const glm::uvec4>();
  std::uint64_t bad = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const glm::uvec4 r = results[i];
    if (r != glm::uvec4(0xfeedu, std::uint32_t(i) * 3, 7, 2 * std::uint32_t(i)) && ++bad <= 3)
      ADD_FAILURE() << "element " << i << " holds " << r.x << " " << r.y << " " << r.z << " " << r.w;
  }
  EXPECT_EQ(bad, 0u);
  // A texel binding's elements are whole texels.
  const BufferBinding ragged[] = {{0, &in, 12}, {1, &out, sizeof(glm::uvec4)}};
  EXPECT_THROW(device.dispatch(*pipeline, ragged, 4), std::invalid_argument);
}

TEST(Runtime, CompilingAheadRunsNothing) {
  Device& device = testDevice();
  PipelineDescription d;
  d.spirv = compileGlslCompute(kTexelKernel, standardShaderDir());
  d.bindings = {BindingKind::UniformTexel, BindingKind::Storage};
  auto pipeline = device.pipeline(d);
  const std::uint64_t n = 1000;
  Buffer in = device.createBuffer(n * sizeof(glm::uvec4));
  Buffer out = device.createBuffer(n * sizeof(glm::uvec4));
  auto inputs = in.as<glm::uvec4>();
  for (std::uint64_t i = 0; i < n; ++i) inputs[i] = glm::uvec4(1, 2, 3, 4);
  const BufferBinding bindings[] = {{0, &in, sizeof(glm::uvec4)}, {1, &out, sizeof(glm::uvec4)}};
  device.compile(*pipeline, bindings);
  auto results = out.as<const glm::uvec4>();
  EXPECT_EQ(std::count(results.begin(), results.end(), glm::uvec4(0)), std::ptrdiff_t(n));
  // The dispatch after it runs the compiled kernel.
  device.dispatch(*pipeline, bindings, n);
  for (std::uint64_t i = 0; i < n; ++i) EXPECT_EQ(results[i], glm::uvec4(4, 3, 2, 1 + i)) << i;
  // A binding that holds no element is refused, as by a dispatch.
  Buffer small = device.createBuffer(8);
  const BufferBinding tooSmall[] = {{0, &in, sizeof(glm::uvec4)}, {1, &small, 32}};
  EXPECT_THROW(device.compile(*pipeline, tooSmall), std::invalid_argument);
}

TEST(Runtime, ConcurrentDispatchesFromSeveralThreads) {
  // The engine thread and others may share one device; each dispatch must
  // see only its own buffers.
  std::vector<std::thread> threads;
  for (std::uint32_t t = 0; t < 4; ++t)
    threads.emplace_back([t] { runIndexKernel(100000 + t * 777, 64 << (t % 3)); });
  for (auto& thread : threads) thread.join();
}

TEST(Runtime, PipelinesAreCachedByContent) {
  Device& device = testDevice();
  auto a = device.pipeline(indexPipeline(64));
  auto b = device.pipeline(indexPipeline(64));
  auto c = device.pipeline(indexPipeline(128));
  EXPECT_EQ(a.get(), b.get());
  EXPECT_NE(a.get(), c.get());
  EXPECT_EQ(c->localSize(), 128u);
  // Left to the device: groups of 256 where it allows them, the same
  // pipeline as one that names that size.
  auto chosen = device.pipeline(indexPipeline(0));
  const DeviceInfo& info = device.info();
  const std::uint32_t expected =
      std::min({256u, info.maxComputeWorkGroupInvocations, info.maxComputeWorkGroupSize[0]}) / 4 * 4;
  EXPECT_EQ(chosen->localSize(), expected);
  EXPECT_EQ(chosen.get(), device.pipeline(indexPipeline(expected)).get());
}

TEST(Runtime, ThePipelineCacheKeepsThoseAskedForLast) {
  // A Studio session makes new kernels at every edit: the cache keeps a
  // fixed number, dropping the one asked for longest ago, and what a
  // holder keeps stays usable.
  Device& device = testDevice();
  PipelineDescription description = indexPipeline(4);
  auto sized = [&](std::uint32_t localSize) {
    description.localSize = localSize;
    return device.pipeline(description);
  };
  const auto first = sized(4);
  std::vector<std::shared_ptr<const ComputePipeline>> later;
  for (std::uint32_t k = 2; k <= Device::kCachedPipelines + 1; ++k) later.push_back(sized(4 * k));
  EXPECT_EQ(device.pipelineCount(), Device::kCachedPipelines);
  EXPECT_EQ(sized(4 * (Device::kCachedPipelines + 1)).get(), later.back().get());  // kept
  const auto again = sized(4);
  EXPECT_NE(again.get(), first.get());  // dropped, so built anew
  EXPECT_EQ(again->localSize(), 4u);
  // The dropped pipeline still runs for whoever holds it.
  Buffer params = device.createBuffer(16);
  Buffer out = device.createBuffer(8 * sizeof(glm::uvec4));
  const BufferBinding bindings[] = {{0, &params, 0}, {1, &out, sizeof(glm::uvec4)}};
  const std::uint32_t salt = 7;
  device.dispatch(*first, bindings, 8, std::as_bytes(std::span(&salt, 1)));
  EXPECT_EQ(out.as<const glm::uvec4>()[5], glm::uvec4(5, 0, 7, 8));
  EXPECT_EQ(device.pipelineCount(), Device::kCachedPipelines);
}

TEST(Runtime, MismatchedBindingsAreRejected) {
  Device& device = testDevice();
  auto pipeline = device.pipeline(indexPipeline(64));
  Buffer small = device.createBuffer(64);
  const std::uint32_t salt = 0;
  const auto push = std::as_bytes(std::span(&salt, 1));
  const BufferBinding onlyOne[] = {{1, &small, sizeof(glm::uvec4)}};
  EXPECT_THROW(device.dispatch(*pipeline, onlyOne, 4, push), std::invalid_argument);
  const BufferBinding tooSmall[] = {{0, &small, 0}, {1, &small, sizeof(glm::uvec4)}};
  EXPECT_THROW(device.dispatch(*pipeline, tooSmall, 100, push), std::invalid_argument);
  const BufferBinding fine[] = {{0, &small, 0}, {1, &small, sizeof(glm::uvec4)}};
  EXPECT_THROW(device.dispatch(*pipeline, fine, 4), std::invalid_argument);  // push constants missing
}

TEST(Runtime, ShaderErrorsNameTheLine) {
  const std::string source = "#version 450\nlayout(local_size_x = 1) in;\nvoid main() {\n  float x = undefinedThing;\n}\n";
  try {
    compileGlslCompute(source, standardShaderDir(), "broken.comp");
    FAIL() << "compiled";
  } catch (const ShaderBuildError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.comp:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("undefinedThing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(compileGlslCompute("#version 450\n#extension GL_GOOGLE_include_directive : require\n"
                                  "#include \"openfl/missing.glsl\"\nvoid main() {}\n",
                                  standardShaderDir()),
               ShaderBuildError);
}

TEST(Runtime, UnknownDeviceIsAnInputError) {
  try {
    Device device("no-such-device-name");
    FAIL() << "opened " << device.info().name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--device");
    EXPECT_NE(e.problem().find(testDevice().info().name), std::string::npos) << e.what();
  }
}

TEST(Runtime, RunawayDispatchTimesOut) {
  // Its own device: a timed-out device refuses further work. lavapipe caps
  // loop trip counts itself, so the long-running work is a huge dispatch:
  // 2^27 invocations take far longer than the 1 ms allowed.
  Device device(std::to_string(testDevice().info().index));
  PipelineDescription d;
  d.spirv = compileGlslCompute(R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "openfl/dispatch.glsl"
#include "openfl/hash.glsl"
layout(std430, binding = 0) buffer Out { uint outputs[]; };
void main() {
  uint h = ofl_hash(ofl_dispatch_element());
  if (h == 0u) outputs[0] = ofl_dispatch_element();
}
)",
                               standardShaderDir());
  d.bindings = {BindingKind::Storage};
  auto pipeline = device.pipeline(d);
  Buffer out = device.createBuffer(sizeof(std::uint32_t));
  const BufferBinding bindings[] = {{0, &out, 0}};
  device.setDispatchTimeout(std::chrono::milliseconds(1));
  EXPECT_THROW(device.dispatch(*pipeline, bindings, 1ull << 27), GpuError);
  EXPECT_THROW(device.dispatch(*pipeline, bindings, 1), GpuError);
}

}  // namespace
}  // namespace openfab::gpu
