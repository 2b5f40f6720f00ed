#include "core/material/graded_material_stage.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace openfab::material {

void GradedMaterialStage::evaluate(const engine::VolumeBatch& batch, engine::MixtureGrid& out) {
  const engine::SlabInfo& slab = batch.slab;
  // Spans cover disjoint voxels, so they can be written in parallel.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch.spans.size()),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const engine::VoxelSpan& s = batch.spans[i];
      const double y = slab.frame.centreMm(slab.originRow + s.row, 1);
      const double z = slab.frame.centreMm(slab.firstLayer + s.layer, 2);
      const std::size_t base = slab.index(s.layer, s.row, 0);
      for (std::int32_t x = s.x0; x < s.x1; ++x) {
        const float f = float(field_.hardShare({slab.frame.centreMm(slab.originColumn + x, 0), y, z}));
        out.setTwo(base + x, soft_, 1 - f, hard_, f);
      }
    }
  });
}

}  // namespace openfab::material
