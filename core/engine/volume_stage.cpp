#include "core/engine/volume_stage.h"

namespace openfab::engine {

void ConstantMaterialStage::evaluate(const VolumeBatch& batch, MixtureGrid& out) {
  for (const VoxelSpan& s : batch.spans) {
    const std::size_t base = batch.slab.index(s.layer, s.row, 0);
    out.fillSingle(base + s.x0, base + s.x1, slot_);
  }
}

}  // namespace openfab::engine
