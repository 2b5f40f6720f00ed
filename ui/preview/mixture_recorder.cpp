#include "ui/preview/mixture_recorder.h"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace openfab::ui {
namespace {

class RecordingStage final : public engine::VolumeStage {
 public:
  RecordingStage(std::unique_ptr<engine::VolumeStage> inner, MixtureRecorder& recorder)
      : inner_(std::move(inner)), recorder_(recorder) {}
  int maxMaterials() const override { return inner_->maxMaterials(); }
  std::uint64_t possibleSlots() const override { return inner_->possibleSlots(); }
  std::size_t bytes() const override { return inner_->bytes(); }
  void compileAhead() override { inner_->compileAhead(); }
  tessellate::SurfacePhase* surfacePhase() override { return inner_->surfacePhase(); }
  void evaluate(const engine::VolumeBatch& batch, engine::MixtureGrid& out) override {
    inner_->evaluate(batch, out);
    recorder_.record(batch, out);
  }

 private:
  std::unique_ptr<engine::VolumeStage> inner_;
  MixtureRecorder& recorder_;
};

}  // namespace

engine::StageFactory MixtureRecorder::wrap(engine::StageFactory inner) {
  return [this, inner = std::move(inner)](const world::FabWorld& world, const world::Object& object,
                                          std::optional<int> materialId) -> std::unique_ptr<engine::VolumeStage> {
    auto stage = inner(world, object, materialId);
    const int wanted = stage->maxMaterials();
    int held = capacity_.load();
    while (held < wanted && !capacity_.compare_exchange_weak(held, wanted)) {
    }
    return std::make_unique<RecordingStage>(std::move(stage), *this);
  };
}

void MixtureRecorder::record(const engine::VolumeBatch& batch, const engine::MixtureGrid& grid) {
  const engine::SlabInfo& slab = batch.slab;
  if (layerMixtures_.voxelCount() == 0) {
    columns_ = slab.columns;
    layerMixtures_ = engine::MixtureGrid(std::size_t(slab.columns) * slab.rows, capacity_);
  }
  // Spans cover disjoint voxels, so they are copied in parallel.
  tbb::parallel_for(std::size_t(0), batch.spans.size(), [&](std::size_t i) {
    const engine::VoxelSpan& span = batch.spans[i];
    if (slab.firstLayer + span.layer != layer_ || span.x1 <= span.x0) return;
    // A span's voxels are consecutive in both grids.
    layerMixtures_.copy(std::size_t(span.row) * columns_ + span.x0, grid, slab.index(span.layer, span.row, span.x0),
                        std::size_t(span.x1 - span.x0));
  });
}

}  // namespace openfab::ui
