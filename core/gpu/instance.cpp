#include "core/gpu/instance.h"

#include <algorithm>
#include <cstring>

#include "core/gpu/gpu_error.h"
#include "core/gpu/vk_struct.h"

namespace openfab::gpu {
namespace {

bool hasInstanceExtension(const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> props(count);
  vkEnumerateInstanceExtensionProperties(nullptr, &count, props.data());
  return std::any_of(props.begin(), props.end(),
                     [&](const VkExtensionProperties& p) { return std::strcmp(p.extensionName, name) == 0; });
}

DeviceInfo describe(VkPhysicalDevice physical, std::uint32_t index) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical, &props);
  DeviceInfo info;
  info.index = index;
  info.name = props.deviceName;
  info.type = props.deviceType;
  info.apiVersion = props.apiVersion;
  info.driverVersion = props.driverVersion;
  const VkPhysicalDeviceLimits& l = props.limits;
  info.maxStorageBufferRange = l.maxStorageBufferRange;
  info.maxUniformBufferRange = l.maxUniformBufferRange;
  info.minStorageBufferOffsetAlignment = std::max<VkDeviceSize>(1, l.minStorageBufferOffsetAlignment);
  info.minUniformBufferOffsetAlignment = std::max<VkDeviceSize>(1, l.minUniformBufferOffsetAlignment);
  info.maxTexelBufferElements = l.maxTexelBufferElements;
  info.minTexelBufferOffsetAlignment = std::max<VkDeviceSize>(1, l.minTexelBufferOffsetAlignment);
  info.maxPushConstantsSize = l.maxPushConstantsSize;
  std::copy_n(l.maxComputeWorkGroupCount, 3, info.maxComputeWorkGroupCount.begin());
  std::copy_n(l.maxComputeWorkGroupSize, 3, info.maxComputeWorkGroupSize.begin());
  info.maxComputeWorkGroupInvocations = l.maxComputeWorkGroupInvocations;
  info.maxComputeSharedMemorySize = l.maxComputeSharedMemorySize;

  std::uint32_t families = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, nullptr);
  std::vector<VkQueueFamilyProperties> family(families);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, family.data());
  info.hasComputeQueue = std::any_of(family.begin(), family.end(), [](const VkQueueFamilyProperties& f) {
    return (f.queueFlags & VK_QUEUE_COMPUTE_BIT) != 0;
  });

  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory);
  for (std::uint32_t h = 0; h < memory.memoryHeapCount; ++h)
    if (memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      info.deviceLocalHeapBytes = std::max<std::uint64_t>(info.deviceLocalHeapBytes, memory.memoryHeaps[h].size);
  return info;
}

}  // namespace

Instance::Instance() {
  auto app = vkStruct<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "OpenFab";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "OpenFab";
  app.apiVersion = VK_API_VERSION_1_3;

  auto create = vkStruct<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  create.pApplicationInfo = &app;
  // Portability drivers (MoltenVK and the like) are only listed when asked
  // for; offering them keeps "whatever the loader has" true everywhere.
  std::vector<const char*> extensions;
  if (hasInstanceExtension(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    create.flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
  create.enabledExtensionCount = std::uint32_t(extensions.size());
  create.ppEnabledExtensionNames = extensions.data();
  VkResult result = vkCreateInstance(&create, nullptr, &instance_);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER || result == VK_ERROR_INITIALIZATION_FAILED)
    throw NoDeviceError("no Vulkan 1.3 implementation found (vkCreateInstance failed); "
                        "install mesa-vulkan-drivers for the lavapipe CPU device");
  checkVk(result, "vkCreateInstance");

  std::uint32_t count = 0;
  result = vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  if (result == VK_SUCCESS) {
    physical_.resize(count);
    result = vkEnumeratePhysicalDevices(instance_, &count, physical_.data());
    physical_.resize(count);
  }
  if (result != VK_SUCCESS && result != VK_INCOMPLETE) {
    vkDestroyInstance(instance_, nullptr);
    checkVk(result, "vkEnumeratePhysicalDevices");
  }
  for (std::uint32_t i = 0; i < physical_.size(); ++i) devices_.push_back(describe(physical_[i], i));
}

Instance::~Instance() { vkDestroyInstance(instance_, nullptr); }

}  // namespace openfab::gpu
