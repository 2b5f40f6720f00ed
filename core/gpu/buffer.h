#pragma once
// A Vulkan buffer in host-visible, coherent memory, persistently mapped:
// the host writes inputs and reads results in place, with no staging copy.
// On lavapipe (and integrated GPUs) that memory is the device's own; on a
// discrete GPU it is system memory the GPU reads over the bus, which suits
// the stream-once access of slab kernels.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include <vulkan/vulkan.h>

namespace openfab::gpu {

class Buffer {
 public:
  Buffer() = default;
  // Use Device::createBuffer. `busy` is the device's flag that a timed-out
  // dispatch may still be writing: then release waits for the device first,
  // so the memory is never freed under a running kernel.
  // `memoryBytes`: what the buffer's memory takes, its contents and the
  // room the device keeps after them.
  Buffer(VkDevice device, VkBuffer buffer, VkDeviceMemory memory, void* mapped, std::size_t bytes,
         std::size_t memoryBytes, std::shared_ptr<const std::atomic<bool>> busy);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  std::size_t size() const { return bytes_; }
  // The memory it holds, for the engine's ledger.
  std::size_t memoryBytes() const { return memoryBytes_; }
  std::span<std::byte> bytes() { return {static_cast<std::byte*>(mapped_), bytes_}; }
  std::span<const std::byte> bytes() const { return {static_cast<const std::byte*>(mapped_), bytes_}; }
  // The mapped contents viewed as an array of T (size() / sizeof(T) elements).
  template <class T>
  std::span<T> as() {
    return {static_cast<T*>(mapped_), bytes_ / sizeof(T)};
  }
  template <class T>
  std::span<const T> as() const {
    return {static_cast<const T*>(mapped_), bytes_ / sizeof(T)};
  }

 private:
  void release();

  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  std::size_t bytes_ = 0;
  std::size_t memoryBytes_ = 0;
  std::shared_ptr<const std::atomic<bool>> busy_;
};

}  // namespace openfab::gpu
