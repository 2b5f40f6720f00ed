#pragma once
// A compute pipeline built from SPIR-V words, with its descriptor set
// layout (set 0: binding i of the kind bindings[i]) and push constants
// (the dispatch header of shaders/openfl/dispatch.glsl, then the kernel's
// own bytes). Owned by Device's pipeline cache.
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace openfab::gpu {

enum class BindingKind : std::uint8_t { Uniform, Storage };

// Bytes of {uint base; uint count;} at push-constant offset 0.
inline constexpr std::uint32_t kDispatchHeaderBytes = 8;

struct PipelineDescription {
  std::vector<std::uint32_t> spirv;
  std::vector<BindingKind> bindings;
  std::uint32_t pushConstantBytes = kDispatchHeaderBytes;  // header included
  std::uint32_t localSize = 64;  // specialisation constant 0 = local_size_x_id 0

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
