#pragma once
// Zero-initialised Vulkan create-info structs with their sType set, so call
// sites fill in only what they use (and -Wextra's missing-initializer
// warning stays meaningful elsewhere).
#include <vulkan/vulkan.h>

namespace openfab::gpu {

template <class T>
T vkStruct(VkStructureType type) {
  T s{};
  s.sType = type;
  return s;
}

}  // namespace openfab::gpu
