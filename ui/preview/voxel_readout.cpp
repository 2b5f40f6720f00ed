#include "ui/preview/voxel_readout.h"

#include <QObject>
#include <QStringList>

namespace openfab::ui {
namespace {

QString slotName(const world::Printer& printer, int slot) {
  if (slot == 0) return QObject::tr("void");
  if (slot > int(printer.materials.size())) return QObject::tr("slot %1").arg(slot);
  return QString::fromStdString(printer.material(slot).name);
}

}  // namespace

QString voxelReadout(const SliceResult& slice, int x, int y) {
  const std::size_t i = slice.pixel(x, y);
  const std::int64_t vx = slice.originColumn + x, vy = slice.originRow + y;
  const world::Printer& p = slice.printer;
  QString text = QObject::tr("voxel (%1, %2, %3) = (%4, %5, %6) mm")
                     .arg(vx).arg(vy).arg(slice.layer + 1)
                     .arg((vx + 0.5) * p.voxelSizeMm(0), 0, 'f', 3)
                     .arg((vy + 0.5) * p.voxelSizeMm(1), 0, 'f', 3)
                     .arg((slice.layer + 0.5) * p.voxelSizeMm(2), 0, 'f', 3);
  text += QObject::tr("  |  material: %1").arg(slotName(p, slice.slots[i]));
  if (i < slice.mixtures.voxelCount() && slice.mixtures.size(i) > 0) {
    QStringList parts;
    const auto materials = slice.mixtures.materials(i);
    const auto quantities = slice.mixtures.quantities(i);
    for (std::size_t k = 0; k < materials.size(); ++k)
      parts << QString("%1 %2%").arg(slotName(p, materials[k])).arg(quantities[k] * 100.0, 0, 'f', 1);
    text += QObject::tr("  |  mixture: %1").arg(parts.join(", "));
  } else {
    text += QObject::tr("  |  mixture: none");
  }
  return text;
}

}  // namespace openfab::ui
