#include "tests/gpu/gpu_harness.h"

#include <cstdlib>
#include <cstring>
#include <random>

#include "core/gpu/glsl_compiler.h"

namespace openfab::gpu::test {

Device& testDevice() {
  static Device device([] {
    const char* selector = std::getenv("OPENFAB_TEST_DEVICE");
    return std::string(selector ? selector : "");
  }());
  return device;
}

std::vector<glm::vec4> evaluate(const std::string& body, const std::vector<glm::vec4>& inputs,
                                const std::vector<std::uint32_t>& texels) {
  const bool textured = !texels.empty();
  std::string source = "#version 450\n#extension GL_GOOGLE_include_directive : require\n";
  if (textured) source += "#define OFL_TEXTURE_BINDING 2\n";
  source += R"(#include "openfl/stdlib.glsl"
#include "openfl/dispatch.glsl"
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { vec4 outputs[]; };
void main() {
  if (!ofl_dispatch_active()) return;
  vec4 p = inputs[ofl_dispatch_local()];
  vec4 result = vec4(0.0);
)" + body + R"(
  outputs[ofl_dispatch_local()] = result;
}
)";
  Device& device = testDevice();
  PipelineDescription description;
  description.spirv = compileGlslCompute(source, standardShaderDir());
  description.bindings = {BindingKind::Storage, BindingKind::Storage};
  if (textured) description.bindings.push_back(BindingKind::UniformTexel);
  auto pipeline = device.pipeline(description);

  Buffer in = device.createBuffer(inputs.size() * sizeof(glm::vec4));
  std::memcpy(in.bytes().data(), inputs.data(), in.size());
  Buffer out = device.createBuffer(inputs.size() * sizeof(glm::vec4));
  Buffer tex = device.createBuffer(texels.size() * sizeof(std::uint32_t));
  if (textured) std::memcpy(tex.bytes().data(), texels.data(), tex.size());
  std::vector<BufferBinding> bindings = {{0, &in, sizeof(glm::vec4)}, {1, &out, sizeof(glm::vec4)}};
  if (textured) bindings.push_back({2, &tex, 0});
  device.dispatch(*pipeline, bindings, inputs.size());
  auto results = out.as<const glm::vec4>();
  return {results.begin(), results.end()};
}

std::vector<glm::vec4> samplePoints(std::size_t count, float range) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> uniform(-range, range);
  std::vector<glm::vec4> points;
  for (float x : {-2.0f, -1.0f, 0.0f, 1.0f, 3.0f}) points.emplace_back(x, -x, 2.0f * x, 0.5f);
  points.emplace_back(1000.25f, -2000.75f, 4000.5f, 0.125f);
  points.emplace_back(-0.0f, 1e-7f, 0.999999f, 0.0f);
  while (points.size() < count) points.emplace_back(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
  return points;
}

}  // namespace openfab::gpu::test
