#include "core/gpu/device.h"

#include <algorithm>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/gpu/dispatch_plan.h"
#include "core/gpu/gpu_error.h"
#include "core/gpu/vk_struct.h"

namespace openfab::gpu {
namespace {

std::uint32_t computeQueueFamily(VkPhysicalDevice physical) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  // A compute-only family is the asynchronous compute engine on discrete GPUs.
  for (std::uint32_t i = 0; i < count; ++i)
    if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) && !(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) return i;
  for (std::uint32_t i = 0; i < count; ++i)
    if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return i;
  throw NoDeviceError("device has no compute queue");
}

// What a buffer of `bytes` binds as a whole: at least one texel, as Vulkan
// forbids empty buffers (a minimal one keeps callers simple), and whole
// texels, so that a texel view of the whole buffer sees its last words.
VkDeviceSize boundBytes(std::size_t bytes) {
  return std::max<VkDeviceSize>((bytes + kTexelBytes - 1) / kTexelBytes * kTexelBytes, kTexelBytes);
}

// Host-visible and coherent is required (persistent mapping without
// flushes); cached is preferred because results are read back on the CPU.
std::uint32_t hostMemoryType(VkPhysicalDevice physical) {
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory);
  const VkMemoryPropertyFlags required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  std::uint32_t chosen = memory.memoryTypeCount;
  for (std::uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if (chosen == memory.memoryTypeCount || (flags & VK_MEMORY_PROPERTY_HOST_CACHED_BIT)) chosen = i;
    if (flags & VK_MEMORY_PROPERTY_HOST_CACHED_BIT) break;
  }
  if (chosen == memory.memoryTypeCount) throw NoDeviceError("device has no host-visible coherent memory");
  return chosen;
}

// The buffer views of one dispatch's texel bindings, destroyed with it.
class TexelViews {
 public:
  explicit TexelViews(VkDevice device) : device_(device) {}
  ~TexelViews() {
    for (VkBufferView v : views_) vkDestroyBufferView(device_, v, nullptr);
  }
  TexelViews(const TexelViews&) = delete;
  TexelViews& operator=(const TexelViews&) = delete;

  // A view of `range` as uvec4 texels; the pointer stays valid (a deque
  // never moves its elements).
  const VkBufferView* create(const VkDescriptorBufferInfo& range) {
    auto info = vkStruct<VkBufferViewCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO);
    info.buffer = range.buffer;
    info.format = kTexelFormat;
    info.offset = range.offset;
    info.range = range.range;
    VkBufferView view = VK_NULL_HANDLE;
    checkVk(vkCreateBufferView(device_, &info, nullptr, &view), "vkCreateBufferView");
    views_.push_back(view);
    return &views_.back();
  }

 private:
  VkDevice device_;
  std::deque<VkBufferView> views_;
};

}  // namespace

Device::Device(std::string_view selector) {
  std::size_t chosen = chooseDevice(instance_.devices(), selector);
  info_ = instance_.devices()[chosen];
  physical_ = instance_.physicalDevice(chosen);
  queueFamily_ = computeQueueFamily(physical_);
  memoryType_ = hostMemoryType(physical_);

  const float priority = 1.0f;
  auto queueInfo = vkStruct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  queueInfo.queueFamilyIndex = queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  auto deviceInfo = vkStruct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  deviceInfo.queueCreateInfoCount = 1;
  deviceInfo.pQueueCreateInfos = &queueInfo;
  checkVk(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_), "vkCreateDevice");
  try {
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    auto poolInfo = vkStruct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    checkVk(vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_), "vkCreateCommandPool");
    auto allocInfo = vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    allocInfo.commandPool = commandPool_;
    allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocInfo.commandBufferCount = 1;
    checkVk(vkAllocateCommandBuffers(device_, &allocInfo, &commands_), "vkAllocateCommandBuffers");
    auto fenceInfo = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
    checkVk(vkCreateFence(device_, &fenceInfo, nullptr, &fence_), "vkCreateFence");
  } catch (...) {
    vkDestroyCommandPool(device_, commandPool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    throw;
  }
}

Device::~Device() {
  vkDeviceWaitIdle(device_);
  pipelines_.clear();
  vkDestroyDescriptorPool(device_, descriptorPool_, nullptr);
  vkDestroyFence(device_, fence_, nullptr);
  vkDestroyCommandPool(device_, commandPool_, nullptr);
  vkDestroyDevice(device_, nullptr);
}

Buffer Device::createBuffer(std::size_t bytes) {
  const VkDeviceSize size = boundBytes(bytes);
  auto info = vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  // A granule of room after the contents, for texel views of whole
  // granules (texelViewBytes).
  info.size = size + kTexelViewGranule;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT |
               VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
               VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  checkVk(vkCreateBuffer(device_, &info, nullptr, &buffer), "vkCreateBuffer");
  VkMemoryRequirements needs;
  vkGetBufferMemoryRequirements(device_, buffer, &needs);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  try {
    if (!(needs.memoryTypeBits & (1u << memoryType_)))
      throw GpuError("buffer memory cannot be host-visible on " + info_.name);
    auto alloc = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    alloc.allocationSize = needs.size;
    alloc.memoryTypeIndex = memoryType_;
    VkResult result = vkAllocateMemory(device_, &alloc, nullptr, &memory);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw OutOfMemoryError("out of GPU memory allocating a buffer of " + std::to_string(bytes) + " bytes on " +
                             info_.name);
    checkVk(result, "vkAllocateMemory");
    checkVk(vkBindBufferMemory(device_, buffer, memory, 0), "vkBindBufferMemory");
    checkVk(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory");
  } catch (...) {
    vkFreeMemory(device_, memory, nullptr);
    vkDestroyBuffer(device_, buffer, nullptr);
    throw;
  }
  std::memset(mapped, 0, info.size);
  return Buffer(device_, buffer, memory, mapped, bytes, needs.size, lost_);
}

std::shared_ptr<const ComputePipeline> Device::pipeline(const PipelineDescription& description) {
  if (description.localSize == 0) {
    // Workgroups of 256 where the device allows: llvmpipe (lavapipe) pays
    // for each workgroup it starts, and the Marble volume phase ran at 32.2
    // M voxels/s in groups of 256 against 31.2-31.4 in groups of 64 (2-core
    // EPYC, alternating runs). A multiple of 4 keeps the surface kernel's
    // 2x2 quads whole.
    PipelineDescription sized = description;
    sized.localSize = std::min({256u, info_.maxComputeWorkGroupInvocations, info_.maxComputeWorkGroupSize[0]}) / 4 * 4;
    return pipeline(sized);
  }
  std::string key = description.cacheKey();
  std::lock_guard lock(pipelineMutex_);
  const std::uint64_t ask = ++pipelineAsks_;
  auto found = pipelines_.find(key);
  if (found != pipelines_.end()) {
    found->second.lastAsked = ask;
    return found->second.pipeline;
  }
  if (pipelines_.size() >= kCachedPipelines) {
    // A scan of a few dozen entries, once per new pipeline (whose build
    // costs far more).
    auto oldest = std::min_element(pipelines_.begin(), pipelines_.end(), [](const auto& a, const auto& b) {
      return a.second.lastAsked < b.second.lastAsked;
    });
    pipelines_.erase(oldest);
  }
  auto built = std::make_shared<const ComputePipeline>(device_, description);
  pipelines_.emplace(std::move(key), CachedPipeline{built, ask});
  return built;
}

std::size_t Device::pipelineCount() {
  std::lock_guard lock(pipelineMutex_);
  return pipelines_.size();
}

void Device::checkBindings(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
                           std::uint64_t elementCount) const {
  const auto& kinds = pipeline.bindings();
  std::vector<bool> bound(kinds.size(), false);
  for (const BufferBinding& b : bindings) {
    if (b.binding >= kinds.size() || bound[b.binding] || b.buffer == nullptr)
      throw std::invalid_argument("binding " + std::to_string(b.binding) + " is unknown, repeated or null");
    bound[b.binding] = true;
    const BindingKind kind = kinds[b.binding];
    const std::string name = "binding " + std::to_string(b.binding);
    if (b.elementBytes > 0) {
      if (kind == BindingKind::Uniform) throw std::invalid_argument("uniform " + name + " cannot be per element");
      if (kind == BindingKind::UniformTexel && b.elementBytes % kTexelBytes != 0)
        throw std::invalid_argument("texel " + name + " needs whole texels per element");
      if (b.buffer->size() < elementCount * b.elementBytes)
        throw std::invalid_argument(name + " holds fewer than " + std::to_string(elementCount) + " elements");
      continue;
    }
    // What a whole-buffer binding of this kind may hold, and the limit's name.
    const auto [range, limit] =
        kind == BindingKind::Uniform        ? std::pair{info_.maxUniformBufferRange, "maxUniformBufferRange"}
        : kind == BindingKind::UniformTexel ? std::pair{maxTexelBufferBytes(), "maxTexelBufferElements"}
                                            : std::pair{info_.maxStorageBufferRange, "maxStorageBufferRange"};
    if (b.buffer->size() > range)
      throw GpuError(name + " of " + std::to_string(b.buffer->size()) + " bytes exceeds the device's " + limit);
  }
  if (std::find(bound.begin(), bound.end(), false) != bound.end())
    throw std::invalid_argument("every binding of the pipeline must be bound");
}

void Device::reserveDescriptorSets(std::uint32_t sets, const DescriptorCounts& descriptors) {
  bool fits = descriptorPool_ != VK_NULL_HANDLE && sets <= poolSets_;
  for (std::size_t k = 0; k < kBindingKinds; ++k) fits = fits && descriptors[k] <= poolDescriptors_[k];
  if (fits) {
    checkVk(vkResetDescriptorPool(device_, descriptorPool_, 0), "vkResetDescriptorPool");
    return;
  }
  vkDestroyDescriptorPool(device_, descriptorPool_, nullptr);
  descriptorPool_ = VK_NULL_HANDLE;
  // Grow geometrically so a sequence of larger dispatches rebuilds rarely.
  poolSets_ = std::max(sets, 2 * poolSets_);
  VkDescriptorPoolSize sizes[kBindingKinds];
  for (std::size_t k = 0; k < kBindingKinds; ++k) {
    poolDescriptors_[k] = std::max({descriptors[k], 2 * poolDescriptors_[k], 1u});
    sizes[k] = {descriptorType(BindingKind(k)), poolDescriptors_[k]};
  }
  auto info = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  info.maxSets = poolSets_;
  info.poolSizeCount = std::uint32_t(kBindingKinds);
  info.pPoolSizes = sizes;
  checkVk(vkCreateDescriptorPool(device_, &info, nullptr, &descriptorPool_), "vkCreateDescriptorPool");
}

void Device::dispatch(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
                      std::uint64_t elementCount, std::span<const std::byte> push) {
  if (elementCount == 0) return;
  checkBindings(pipeline, bindings, elementCount);
  if (kDispatchHeaderBytes + push.size() != pipeline.pushConstantBytes())
    throw std::invalid_argument("push constants must be " +
                                std::to_string(pipeline.pushConstantBytes() - kDispatchHeaderBytes) + " bytes");
  if (elementCount > 0xffffffffull) throw GpuError("a dispatch is limited to 2^32 - 1 elements");

  std::vector<ElementBuffer> elementBuffers;
  for (const BufferBinding& b : bindings)
    elementBuffers.push_back({b.elementBytes, pipeline.bindings()[b.binding] == BindingKind::UniformTexel});
  const DispatchLimits limits{info_.maxStorageBufferRange, info_.minStorageBufferOffsetAlignment,
                              info_.maxComputeWorkGroupCount[0], maxTexelBufferBytes(),
                              info_.minTexelBufferOffsetAlignment};
  submit(pipeline, bindings, planDispatch(elementCount, pipeline.localSize(), elementBuffers, limits), push);
}

void Device::compile(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings) {
  checkBindings(pipeline, bindings, 1);
  // One element's chunk of no workgroups: nothing runs, but the driver
  // compiles the kernel for the views a chunk binds (whole granules, so
  // those of every later chunk).
  const std::vector<std::byte> push(pipeline.pushConstantBytes() - kDispatchHeaderBytes);
  submit(pipeline, bindings, {{0, 1, 0}}, push);
}

void Device::submit(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
                    const std::vector<DispatchChunk>& chunks, std::span<const std::byte> push) {
  std::lock_guard lock(dispatchMutex_);
  if (lost_->load()) throw GpuError("the device " + info_.name + " is unusable after an earlier dispatch timed out");
  const auto chunkCount = std::uint32_t(chunks.size());
  DescriptorCounts descriptors{};
  for (const BufferBinding& b : bindings) descriptors[std::size_t(pipeline.bindings()[b.binding])] += chunkCount;
  reserveDescriptorSets(chunkCount, descriptors);

  std::vector<VkDescriptorSetLayout> layouts(chunkCount, pipeline.setLayout());
  std::vector<VkDescriptorSet> sets(chunkCount);
  auto allocInfo = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  allocInfo.descriptorPool = descriptorPool_;
  allocInfo.descriptorSetCount = chunkCount;
  allocInfo.pSetLayouts = layouts.data();
  checkVk(vkAllocateDescriptorSets(device_, &allocInfo, sets.data()), "vkAllocateDescriptorSets");

  // Texel views live until the dispatch has finished (or failed).
  TexelViews views(device_);
  std::vector<VkDescriptorBufferInfo> infos;
  infos.reserve(std::size_t(chunkCount) * bindings.size());
  std::vector<VkWriteDescriptorSet> writes;
  for (std::uint32_t c = 0; c < chunkCount; ++c) {
    for (const BufferBinding& b : bindings) {
      const BindingKind kind = pipeline.bindings()[b.binding];
      // A whole buffer is bound without the room createBuffer leaves after it.
      const VkDeviceSize whole = boundBytes(b.buffer->size());
      VkDescriptorBufferInfo range{b.buffer->handle(), 0, whole};
      if (b.elementBytes > 0) {
        range.offset = chunks[c].first * b.elementBytes;
        range.range = kind == BindingKind::UniformTexel
                          ? texelViewBytes(chunks[c].count, b.elementBytes, whole + kTexelViewGranule - range.offset,
                                           maxTexelBufferBytes())
                          : VkDeviceSize(chunks[c].count) * b.elementBytes;
      }
      auto write = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
      write.dstSet = sets[c];
      write.dstBinding = b.binding;
      write.descriptorCount = 1;
      write.descriptorType = descriptorType(kind);
      if (kind == BindingKind::UniformTexel) {
        write.pTexelBufferView = views.create(range);
      } else {
        infos.push_back(range);
        write.pBufferInfo = &infos.back();
      }
      writes.push_back(write);
    }
  }
  vkUpdateDescriptorSets(device_, std::uint32_t(writes.size()), writes.data(), 0, nullptr);

  checkVk(vkResetCommandBuffer(commands_, 0), "vkResetCommandBuffer");
  auto begin = vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  checkVk(vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer");
  vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.handle());
  std::vector<std::byte> pushData(pipeline.pushConstantBytes());
  if (!push.empty()) std::memcpy(pushData.data() + kDispatchHeaderBytes, push.data(), push.size());
  for (std::uint32_t c = 0; c < chunkCount; ++c) {
    const std::uint32_t header[2] = {std::uint32_t(chunks[c].first), chunks[c].count};
    std::memcpy(pushData.data(), header, sizeof header);
    vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &sets[c], 0, nullptr);
    vkCmdPushConstants(commands_, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, std::uint32_t(pushData.size()),
                       pushData.data());
    vkCmdDispatch(commands_, chunks[c].groups, 1, 1);
  }
  // Shader writes must be made visible to host reads of the mapped memory.
  auto barrier = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
  checkVk(vkEndCommandBuffer(commands_), "vkEndCommandBuffer");

  auto submit = vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands_;
  checkVk(vkQueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit");
  const auto timeoutNs = std::uint64_t(std::chrono::nanoseconds(timeout_).count());
  VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, timeoutNs);
  if (waited == VK_TIMEOUT) {
    lost_->store(true);
    throw GpuError("a compute dispatch ran longer than " + std::to_string(timeout_.count()) +
                   " ms on " + info_.name + " (runaway kernel?)");
  }
  checkVk(waited, "vkWaitForFences");
  checkVk(vkResetFences(device_, 1, &fence_), "vkResetFences");
}

}  // namespace openfab::gpu
