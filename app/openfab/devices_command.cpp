// `openfab devices [--device SEL]`: lists every Vulkan device the loader
// offers with the limits that shape OpenFab's kernels, and marks the one a
// render would use (the default choice, or the one --device selects).
#include "app/openfab/devices_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "core/common/error.h"
#include "core/gpu/gpu_error.h"
#include "core/gpu/instance.h"

namespace openfab::cli {
namespace {

std::string mebibytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes >= (1ull << 30) ? "%.1f GiB" : "%.0f MiB",
                bytes >= (1ull << 30) ? double(bytes) / (1ull << 30) : double(bytes) / (1ull << 20));
  return text;
}

void printDevice(const gpu::DeviceInfo& d, bool chosen) {
  std::printf("%s %u: %s\n", chosen ? "*" : " ", d.index, d.name.c_str());
  std::printf("     type %s, Vulkan %s, driver version %u%s\n", std::string(gpu::deviceTypeName(d.type)).c_str(),
              gpu::versionString(d.apiVersion).c_str(), d.driverVersion,
              d.usable() ? "" : "  (unusable: OpenFab needs Vulkan 1.3 with a compute queue)");
  std::printf("     storage buffer range %s, uniform buffer range %llu KiB, push constants %u B\n",
              mebibytes(d.maxStorageBufferRange).c_str(), (unsigned long long)(d.maxUniformBufferRange / 1024),
              d.maxPushConstantsSize);
  std::printf("     workgroups up to %u x %u x %u, workgroup size up to %u x %u x %u (%u invocations), "
              "shared memory %u KiB\n",
              d.maxComputeWorkGroupCount[0], d.maxComputeWorkGroupCount[1], d.maxComputeWorkGroupCount[2],
              d.maxComputeWorkGroupSize[0], d.maxComputeWorkGroupSize[1], d.maxComputeWorkGroupSize[2],
              d.maxComputeWorkGroupInvocations, d.maxComputeSharedMemorySize / 1024);
  std::printf("     device-local memory %s\n", mebibytes(d.deviceLocalHeapBytes).c_str());
}

void runDevices(const std::string& selector) {
  try {
    const gpu::Instance instance;
    const auto& devices = instance.devices();
    const std::size_t chosen = gpu::chooseDevice(devices, selector);
    for (std::size_t i = 0; i < devices.size(); ++i) printDevice(devices[i], i == chosen);
    std::printf("* = used by render%s\n", selector.empty() ? " (pick another with --device INDEX|NAME)" : "");
  } catch (const gpu::NoDeviceError& e) {
    // Missing drivers are the environment's fault, not OpenFab's.
    throw InputError("Vulkan", e.what());
  }
}

}  // namespace

void addDevicesCommand(CLI::App& app) {
  auto selector = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "devices", "List the Vulkan devices for fablet kernels (discrete GPU, integrated GPU, CPU/lavapipe) and "
                 "mark the one used by default");
  sub->add_option("--device", *selector,
                  "Mark the device this selection picks: an index from this list or part of a device name");
  sub->callback([selector] { runDevices(*selector); });
}

}  // namespace openfab::cli
