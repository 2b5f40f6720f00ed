#include "core/world/printer.h"

namespace openfab::world {

int Printer::slotOf(int materialId) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].id == materialId) return static_cast<int>(i) + 1;
  return 0;
}

}  // namespace openfab::world
