#include "core/engine/volume_stage.h"

namespace openfab::engine {

void ConstantMaterialStage::evaluate(const VolumeBatch& batch, MixtureGrid& out) {
  for (const VoxelSpan& s : batch.spans) {
    const std::size_t base = batch.slab.index(s.layer, s.row, 0);
    for (std::int32_t x = s.x0; x < s.x1; ++x) out.setSingle(base + x, slot_);
  }
}

}  // namespace openfab::engine
