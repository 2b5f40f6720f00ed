#pragma once
// What the status bar reports about the machine: the compute device the
// fablet runtime would use (a GPU, or lavapipe, Mesa's CPU Vulkan) and the
// process's memory.
#include <cstddef>

#include <QString>

namespace openfab::ui {

// Probes Vulkan once (slow: call off the UI thread). Never throws.
QString computeDeviceDescription();

// Resident memory of this process now, in bytes (0 if unknown).
std::size_t residentBytes();

// "123 MB" style.
QString formatBytes(double bytes);

}  // namespace openfab::ui
