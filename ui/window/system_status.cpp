#include "ui/window/system_status.h"

#include <unistd.h>

#include <fstream>

#include <QObject>
#include <QSettings>

#include "core/gpu/instance.h"

namespace openfab::ui {

std::string computeDeviceSelector() { return QSettings().value("compute/device").toString().toStdString(); }

QString computeDeviceDescription(const std::string& selector) {
  try {
    const gpu::Instance instance;
    const auto& devices = instance.devices();
    const gpu::DeviceInfo& chosen = devices[gpu::chooseDevice(devices, selector)];
    const bool cpu = chosen.type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    return QString("%1: %2 (Vulkan %3)")
        .arg(cpu ? QObject::tr("CPU Vulkan (lavapipe)") : QObject::tr("GPU"))
        .arg(QString::fromStdString(chosen.name))
        .arg(QString::fromStdString(gpu::versionString(chosen.apiVersion)));
  } catch (const std::exception& e) {
    return QObject::tr("no Vulkan device (%1)").arg(QString::fromStdString(e.what()).left(80));
  }
}

std::size_t residentBytes() {
  // /proc/self/statm: size resident shared ... in pages.
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  if (!(statm >> size >> resident)) return 0;
  return resident * std::size_t(::sysconf(_SC_PAGESIZE));
}

QString formatBytes(double bytes) {
  const char* units[] = {"B", "KB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
  return QString("%1 %2").arg(bytes, 0, 'f', u == 0 ? 0 : 1).arg(units[u]);
}

}  // namespace openfab::ui
