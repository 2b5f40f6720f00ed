#pragma once
// One Vulkan logical device with a compute queue: buffers, cached compute
// pipelines, and synchronous chunked dispatches. All methods are
// thread-safe (one dispatch runs at a time; the driver parallelises within
// it, e.g. lavapipe over all cores). Buffers and pipelines it hands out
// must be released before the Device is destroyed.
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include <vulkan/vulkan.h>

#include "core/gpu/buffer.h"
#include "core/gpu/compute_pipeline.h"
#include "core/gpu/dispatch_plan.h"
#include "core/gpu/device_info.h"
#include "core/gpu/instance.h"

namespace openfab::gpu {

// A buffer bound to one binding of a dispatch. With elementBytes == 0 the
// whole buffer is bound (uniforms, textures, tables: it must fit the
// device's range limit); with elementBytes > 0 the buffer holds one record
// of that size per dispatched element and each chunk binds its own slice.
struct BufferBinding {
  std::uint32_t binding = 0;
  const Buffer* buffer = nullptr;
  std::uint32_t elementBytes = 0;
};

class Device {
 public:
  // Opens the device chosen by chooseDevice(selector) (see device_info.h).
  explicit Device(std::string_view selector = {});
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const DeviceInfo& info() const { return info_; }

  // Host-visible, coherent, persistently mapped; zero-filled.
  Buffer createBuffer(std::size_t bytes);

  // The pipeline for this exact description, built once and cached by
  // content: the kCachedPipelines asked for last stay, so a Studio session,
  // which makes new kernels at every edit, does not grow without end (a
  // compiled pipeline held about 1 MB on lavapipe). Holders keep theirs.
  static constexpr std::size_t kCachedPipelines = 64;
  std::shared_ptr<const ComputePipeline> pipeline(const PipelineDescription& description);
  // Pipelines the cache holds.
  std::size_t pipelineCount();

  // Runs `elementCount` invocations of `pipeline` (in chunks under the
  // device limits, see dispatch_plan.h) and waits until their writes are
  // visible to the host. `push` is the kernel's push-constant data after the
  // 8-byte dispatch header. Throws GpuError on a timeout (a runaway kernel)
  // or a lost device, std::invalid_argument when the bindings do not match
  // the pipeline's layout or are too small (a bug in the caller).
  void dispatch(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
                std::uint64_t elementCount, std::span<const std::byte> push = {});

  // Has the driver compile `pipeline` for these bindings now, running none
  // of it: lavapipe compiles a kernel when it is first dispatched.
  void compile(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings);

  // Longest a dispatch may run before it is reported as a runaway.
  void setDispatchTimeout(std::chrono::milliseconds timeout) { timeout_ = timeout; }

 private:
  // The most bytes a texel buffer view may span.
  std::uint64_t maxTexelBufferBytes() const { return info_.maxTexelBufferElements * kTexelBytes; }
  void checkBindings(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
                     std::uint64_t elementCount) const;
  // Records the chunks' dispatches, submits them and waits.
  void submit(const ComputePipeline& pipeline, std::span<const BufferBinding> bindings,
              const std::vector<DispatchChunk>& chunks, std::span<const std::byte> push);
  // Descriptors of each BindingKind, indexed by the kind.
  using DescriptorCounts = std::array<std::uint32_t, kBindingKinds>;
  void reserveDescriptorSets(std::uint32_t sets, const DescriptorCounts& descriptors);

  Instance instance_;
  DeviceInfo info_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queueFamily_ = 0;
  std::uint32_t memoryType_ = 0;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
  std::uint32_t poolSets_ = 0;
  DescriptorCounts poolDescriptors_{};
  std::chrono::milliseconds timeout_{std::chrono::seconds(60)};
  // A dispatch timed out: the queue may still run it, so the device refuses
  // work and buffers wait for it before freeing their memory.
  std::shared_ptr<std::atomic<bool>> lost_ = std::make_shared<std::atomic<bool>>(false);

  std::mutex pipelineMutex_;
  struct CachedPipeline {
    std::shared_ptr<const ComputePipeline> pipeline;
    std::uint64_t lastAsked = 0;  // of pipelineAsks_
  };
  std::unordered_map<std::string, CachedPipeline> pipelines_;
  std::uint64_t pipelineAsks_ = 0;
  std::mutex dispatchMutex_;  // guards the queue, command buffer, fence and descriptor pool
};

}  // namespace openfab::gpu
