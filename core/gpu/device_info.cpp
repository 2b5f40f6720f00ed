#include "core/gpu/device_info.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>

#include "core/common/error.h"
#include "core/gpu/gpu_error.h"

namespace openfab::gpu {
namespace {

// Lower is better: the order the brief and the thesis prefer.
int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

std::string describeAll(std::span<const DeviceInfo> devices) {
  std::string list;
  for (const DeviceInfo& d : devices)
    list += "\n  " + std::to_string(d.index) + ": " + d.name + " (" + std::string(deviceTypeName(d.type)) + ", Vulkan " +
            versionString(d.apiVersion) + (d.usable() ? ")" : ", unusable: needs Vulkan 1.3 and a compute queue)");
  return list;
}

std::optional<std::size_t> parseIndex(std::string_view s) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::nullopt;
  return std::stoul(std::string(s));
}

}  // namespace

bool DeviceInfo::usable() const { return hasComputeQueue && apiVersion >= VK_API_VERSION_1_3; }

std::string_view deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::string versionString(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::size_t chooseDevice(std::span<const DeviceInfo> devices, std::string_view selector) {
  if (std::none_of(devices.begin(), devices.end(), [](const DeviceInfo& d) { return d.usable(); }))
    throw NoDeviceError("no usable Vulkan device (need Vulkan 1.3 with compute); found:" +
                        (devices.empty() ? std::string(" none") : describeAll(devices)) +
                        "\ninstall mesa-vulkan-drivers for the lavapipe CPU device");
  if (selector.empty()) {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (std::size_t i = 0; i < devices.size(); ++i)
      if (devices[i].usable() && (best == std::numeric_limits<std::size_t>::max() ||
                                  typeRank(devices[i].type) < typeRank(devices[best].type)))
        best = i;
    return best;
  }
  const std::string wanted = lower(selector);
  const std::optional<std::size_t> index = parseIndex(selector);
  for (std::size_t i = 0; i < devices.size(); ++i) {
    bool matches = index ? devices[i].index == *index : lower(devices[i].name).find(wanted) != std::string::npos;
    if (!matches) continue;
    if (!devices[i].usable())
      throw InputError("--device", "device '" + devices[i].name + "' cannot run OpenFab kernels; devices:" +
                                       describeAll(devices));
    return i;
  }
  throw InputError("--device", "no Vulkan device matches '" + std::string(selector) + "'; devices:" +
                                   describeAll(devices));
}

}  // namespace openfab::gpu
