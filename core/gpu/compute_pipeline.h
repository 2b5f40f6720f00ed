#pragma once
// A compute pipeline built from SPIR-V words, with its descriptor set
// layout (set 0: binding i of the kind bindings[i]) and push constants
// (the dispatch header of shaders/openfl/dispatch.glsl, then the kernel's
// own bytes). Owned by Device's pipeline cache.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

namespace openfab::gpu {

// What a binding's buffer is to the shader. UniformTexel is a read-only
// buffer viewed as uvec4 texels (VK_FORMAT_R32G32B32A32_UINT, read with
// texelFetch on a usamplerBuffer): lavapipe fetches texels for all lanes in
// vector code, where it reads a storage buffer one lane and one word at a
// time behind a bounds check, so per-element inputs read far faster as
// texels (docs/openfl.md).
enum class BindingKind : std::uint8_t { Uniform, Storage, UniformTexel };
inline constexpr std::size_t kBindingKinds = 3;
// The format of UniformTexel views, and the bytes of one texel.
inline constexpr VkFormat kTexelFormat = VK_FORMAT_R32G32B32A32_UINT;
inline constexpr std::uint32_t kTexelBytes = 16;

VkDescriptorType descriptorType(BindingKind kind);
// The kind a fablet's reflection names "uniform", "storage" or "texel";
// throws std::invalid_argument for any other name.
BindingKind bindingKindNamed(std::string_view name);

// Bytes of {uint base; uint count;} at push-constant offset 0.
inline constexpr std::uint32_t kDispatchHeaderBytes = 8;

struct PipelineDescription {
  std::vector<std::uint32_t> spirv;
  std::vector<BindingKind> bindings;
  std::uint32_t pushConstantBytes = kDispatchHeaderBytes;  // header included
  // Specialisation constant 0 = local_size_x_id 0; 0 leaves it to
  // Device::pipeline, which picks the device's.
  std::uint32_t localSize = 0;

  // The exact content, so the cache can never confuse two pipelines.
  std::string cacheKey() const;
};

class ComputePipeline {
 public:
  // Throws ShaderBuildError when the driver rejects the module.
  ComputePipeline(VkDevice device, const PipelineDescription& description);
  ~ComputePipeline();
  ComputePipeline(const ComputePipeline&) = delete;
  ComputePipeline& operator=(const ComputePipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout setLayout() const { return setLayout_; }
  const std::vector<BindingKind>& bindings() const { return bindings_; }
  std::uint32_t pushConstantBytes() const { return pushConstantBytes_; }
  std::uint32_t localSize() const { return localSize_; }

 private:
  void destroy();

  VkDevice device_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  std::vector<BindingKind> bindings_;
  std::uint32_t pushConstantBytes_;
  std::uint32_t localSize_;
};

}  // namespace openfab::gpu
