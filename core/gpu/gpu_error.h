#pragma once
// Errors of the GPU runtime. They derive from std::runtime_error (exit code
// 1 at the command line) because they describe the machine, not the user's
// input; a --device that matches nothing is an InputError instead.
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace openfab::gpu {

class GpuError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// No Vulkan implementation or no device at all (install mesa-vulkan-drivers
// for lavapipe).
class NoDeviceError : public GpuError {
 public:
  using GpuError::GpuError;
};

// Host or device memory ran out; callers may retry with smaller slabs.
class OutOfMemoryError : public GpuError {
 public:
  using GpuError::GpuError;
};

// GLSL did not compile or link; what() carries glslang's log.
class ShaderBuildError : public GpuError {
 public:
  using GpuError::GpuError;
};

// Throws the error matching `result` unless it is VK_SUCCESS; `what` names
// the operation, e.g. "vkCreateDevice".
void checkVk(VkResult result, const char* what);

}  // namespace openfab::gpu
