#pragma once
// What the status bar reports about the machine: the compute device the
// fablet runtime would use (a GPU, or lavapipe, Mesa's CPU Vulkan) and the
// process's memory.
#include <cstddef>
#include <string>

#include <QString>

namespace openfab::ui {

// The compute device the user chose (QSettings "compute/device": a
// gpu::chooseDevice selector, a device index or part of its name); empty
// for the best device.
std::string computeDeviceSelector();

// The device `selector` picks, as gpu::Device (and so the fablet runtime)
// would open it. Probes Vulkan (slow: call off the UI thread). Never throws.
QString computeDeviceDescription(const std::string& selector);

// Resident memory of this process now, in bytes (0 if unknown).
std::size_t residentBytes();

// "123 MB" style.
QString formatBytes(double bytes);

}  // namespace openfab::ui
