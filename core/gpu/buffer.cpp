#include "core/gpu/buffer.h"

#include <utility>

namespace openfab::gpu {

Buffer::Buffer(VkDevice device, VkBuffer buffer, VkDeviceMemory memory, void* mapped, std::size_t bytes,
               std::size_t memoryBytes, std::shared_ptr<const std::atomic<bool>> busy)
    : device_(device), buffer_(buffer), memory_(memory), mapped_(mapped), bytes_(bytes), memoryBytes_(memoryBytes),
      busy_(std::move(busy)) {}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept
    : device_(std::exchange(other.device_, VK_NULL_HANDLE)),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      mapped_(std::exchange(other.mapped_, nullptr)),
      bytes_(std::exchange(other.bytes_, 0)),
      memoryBytes_(std::exchange(other.memoryBytes_, 0)),
      busy_(std::move(other.busy_)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    mapped_ = std::exchange(other.mapped_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
    memoryBytes_ = std::exchange(other.memoryBytes_, 0);
    busy_ = std::move(other.busy_);
  }
  return *this;
}

void Buffer::release() {
  if (device_ == VK_NULL_HANDLE) return;
  if (busy_ && busy_->load()) vkDeviceWaitIdle(device_);
  vkDestroyBuffer(device_, buffer_, nullptr);
  vkFreeMemory(device_, memory_, nullptr);  // implicitly unmaps
  device_ = VK_NULL_HANDLE;
}

}  // namespace openfab::gpu
