#pragma once
// The Vulkan instance (RAII) and the physical devices the loader offers.
// Whatever ICDs the loader finds are enumerated, lavapipe included, so no
// VK_ICD_FILENAMES is needed on a stock Debian with mesa-vulkan-drivers.
#include <vector>

#include <vulkan/vulkan.h>

#include "core/gpu/device_info.h"

namespace openfab::gpu {

class Instance {
 public:
  // Throws NoDeviceError when there is no Vulkan 1.3 loader / driver.
  Instance();
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const { return instance_; }
  const std::vector<DeviceInfo>& devices() const { return devices_; }
  VkPhysicalDevice physicalDevice(std::size_t i) const { return physical_[i]; }

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  std::vector<VkPhysicalDevice> physical_;
  std::vector<DeviceInfo> devices_;
};

}  // namespace openfab::gpu
