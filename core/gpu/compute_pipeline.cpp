#include "core/gpu/compute_pipeline.h"

#include <stdexcept>

#include "core/gpu/gpu_error.h"
#include "core/gpu/vk_struct.h"

namespace openfab::gpu {
namespace {

template <class T>
void appendBytes(std::string& key, const T* data, std::size_t count) {
  key.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

}  // namespace

VkDescriptorType descriptorType(BindingKind kind) {
  switch (kind) {
    case BindingKind::Uniform: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case BindingKind::Storage: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case BindingKind::UniformTexel: return VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER;
  }
  return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

BindingKind bindingKindNamed(std::string_view name) {
  if (name == "uniform") return BindingKind::Uniform;
  if (name == "storage") return BindingKind::Storage;
  if (name == "texel") return BindingKind::UniformTexel;
  throw std::invalid_argument("unknown binding kind '" + std::string(name) + "'");
}

std::string PipelineDescription::cacheKey() const {
  std::string key;
  std::uint32_t header[3] = {pushConstantBytes, localSize, std::uint32_t(bindings.size())};
  appendBytes(key, header, 3);
  appendBytes(key, bindings.data(), bindings.size());
  appendBytes(key, spirv.data(), spirv.size());
  return key;
}

ComputePipeline::ComputePipeline(VkDevice device, const PipelineDescription& d)
    : device_(device), bindings_(d.bindings), pushConstantBytes_(d.pushConstantBytes), localSize_(d.localSize) {
  if (d.spirv.empty() || d.pushConstantBytes < kDispatchHeaderBytes || d.localSize == 0)
    throw ShaderBuildError("compute pipeline needs SPIR-V, a workgroup size and the 8-byte dispatch header");
  try {
    std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
    for (std::uint32_t i = 0; i < d.bindings.size(); ++i)
      layoutBindings.push_back({i, descriptorType(d.bindings[i]), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
    auto setInfo = vkStruct<VkDescriptorSetLayoutCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
    setInfo.bindingCount = std::uint32_t(layoutBindings.size());
    setInfo.pBindings = layoutBindings.data();
    checkVk(vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &setLayout_), "vkCreateDescriptorSetLayout");

    VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, d.pushConstantBytes};
    auto layoutInfo = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    checkVk(vkCreatePipelineLayout(device_, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

    auto moduleInfo = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    moduleInfo.codeSize = d.spirv.size() * sizeof(std::uint32_t);
    moduleInfo.pCode = d.spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    VkResult moduleResult = vkCreateShaderModule(device_, &moduleInfo, nullptr, &module);
    if (moduleResult == VK_ERROR_INVALID_SHADER_NV)
      throw ShaderBuildError("the Vulkan driver rejected the SPIR-V module");
    checkVk(moduleResult, "vkCreateShaderModule");

    VkSpecializationMapEntry entry{0, 0, sizeof(std::uint32_t)};
    VkSpecializationInfo specialization{1, &entry, sizeof(std::uint32_t), &localSize_};
    auto pipelineInfo = vkStruct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
    pipelineInfo.stage = vkStruct<VkPipelineShaderStageCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.stage.pSpecializationInfo = &specialization;
    pipelineInfo.layout = layout_;
    VkResult result = vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_);
    vkDestroyShaderModule(device_, module, nullptr);
    if (result != VK_SUCCESS && result != VK_ERROR_OUT_OF_HOST_MEMORY && result != VK_ERROR_OUT_OF_DEVICE_MEMORY)
      throw ShaderBuildError("the Vulkan driver could not build the compute pipeline (VkResult " +
                             std::to_string(int(result)) + ")");
    checkVk(result, "vkCreateComputePipelines");
  } catch (...) {
    destroy();
    throw;
  }
}

ComputePipeline::~ComputePipeline() { destroy(); }

void ComputePipeline::destroy() {
  vkDestroyPipeline(device_, pipeline_, nullptr);
  vkDestroyPipelineLayout(device_, layout_, nullptr);
  vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

}  // namespace openfab::gpu
