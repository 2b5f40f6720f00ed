#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/gpu/device_info.h"
#include "core/gpu/gpu_error.h"

namespace openfab::gpu {
namespace {

DeviceInfo device(std::uint32_t index, const char* name, VkPhysicalDeviceType type,
                  std::uint32_t api = VK_API_VERSION_1_3) {
  DeviceInfo d;
  d.index = index;
  d.name = name;
  d.type = type;
  d.apiVersion = api;
  d.hasComputeQueue = true;
  return d;
}

const std::vector<DeviceInfo> kMachine = {
    device(0, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU),
    device(1, "Intel(R) UHD Graphics 770", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
    device(2, "NVIDIA GeForce RTX 4090", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
    device(3, "Old Radeon", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, VK_API_VERSION_1_1),
};

TEST(DeviceSelection, PrefersDiscreteThenIntegratedThenCpu) {
  EXPECT_EQ(chooseDevice(kMachine, ""), 2u);
  EXPECT_EQ(chooseDevice(std::span(kMachine).first(2), ""), 1u);
  EXPECT_EQ(chooseDevice(std::span(kMachine).first(1), ""), 0u);
}

TEST(DeviceSelection, SkipsDevicesBelowVulkan13) {
  std::vector<DeviceInfo> machine = {kMachine[3], kMachine[0]};
  EXPECT_EQ(chooseDevice(machine, ""), 1u);
}

TEST(DeviceSelection, ExplicitIndexOrNameSubstring) {
  EXPECT_EQ(chooseDevice(kMachine, "0"), 0u);
  EXPECT_EQ(chooseDevice(kMachine, "1"), 1u);
  EXPECT_EQ(chooseDevice(kMachine, "LLVMpipe"), 0u);
  EXPECT_EQ(chooseDevice(kMachine, "uhd"), 1u);
}

TEST(DeviceSelection, UnmatchedOrUnusableSelectionIsAnInputError) {
  try {
    chooseDevice(kMachine, "matrox");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--device");
    EXPECT_NE(e.problem().find("matrox"), std::string::npos);
    EXPECT_NE(e.problem().find("2: NVIDIA GeForce RTX 4090 (discrete GPU, Vulkan 1.3.0)"), std::string::npos)
        << e.problem();
  }
  EXPECT_THROW(chooseDevice(kMachine, "7"), InputError);
  EXPECT_THROW(chooseDevice(kMachine, "radeon"), InputError);
}

TEST(DeviceSelection, NoUsableDeviceAtAll) {
  EXPECT_THROW(chooseDevice({}, ""), NoDeviceError);
  EXPECT_THROW(chooseDevice(std::span(kMachine).subspan(3), ""), NoDeviceError);
}

}  // namespace
}  // namespace openfab::gpu
