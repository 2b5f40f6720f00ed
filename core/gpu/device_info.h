#pragma once
// What the runtime knows about a Vulkan physical device, and the default /
// explicit (--device) choice among them. Pure data, so selection is tested
// without a GPU.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

namespace openfab::gpu {

struct DeviceInfo {
  std::uint32_t index = 0;  // position in the loader's enumeration
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  std::uint32_t apiVersion = 0;
  std::uint32_t driverVersion = 0;
  bool hasComputeQueue = false;
  std::uint64_t maxStorageBufferRange = 0;
  std::uint64_t maxUniformBufferRange = 0;
  std::uint64_t minStorageBufferOffsetAlignment = 1;
  std::uint64_t minUniformBufferOffsetAlignment = 1;
  std::uint64_t maxTexelBufferElements = 0;
  std::uint64_t minTexelBufferOffsetAlignment = 1;
  std::uint32_t maxPushConstantsSize = 0;
  std::array<std::uint32_t, 3> maxComputeWorkGroupCount{};
  std::array<std::uint32_t, 3> maxComputeWorkGroupSize{};
  std::uint32_t maxComputeWorkGroupInvocations = 0;
  std::uint32_t maxComputeSharedMemorySize = 0;
  std::uint64_t deviceLocalHeapBytes = 0;  // largest DEVICE_LOCAL heap

  // Vulkan 1.3 with a compute queue: what the runtime needs.
  bool usable() const;
};

// "discrete GPU", "integrated GPU", "virtual GPU", "CPU", "other".
std::string_view deviceTypeName(VkPhysicalDeviceType type);
// "1.3.238"
std::string versionString(std::uint32_t apiVersion);

// Index into `devices` of the device to use. An empty selector picks the
// best usable device: discrete GPU, then integrated, then virtual, then CPU
// (lavapipe), the first enumerated on ties. A selector of digits picks that
// enumeration index; any other text picks the first device whose name
// contains it, case-insensitively. Throws InputError naming "--device" and
// listing the devices when nothing usable matches, NoDeviceError when there
// are no usable devices at all.
std::size_t chooseDevice(std::span<const DeviceInfo> devices, std::string_view selector);

}  // namespace openfab::gpu
