#pragma once
// Keeps the pre-dither mixtures of one layer for the hover readout. The
// engine hands only dithered slots to its sink, so the recorder wraps every
// volume stage: after a stage writes its voxels' mixtures, the recorder
// copies those of the previewed layer. The engine calls stages one at a
// time from its own thread, so no locking is needed. The stages live as
// long as the preview session; each slice names its layer with record().
#include <atomic>
#include <memory>

#include "core/engine/placed_object.h"

namespace openfab::ui {

class MixtureRecorder {
 public:
  // Wraps `inner` so every stage it makes reports to this recorder, which
  // must outlive the render.
  engine::StageFactory wrap(engine::StageFactory inner);

  // Records `layer` from now on, dropping what was recorded before.
  void record(int layer) {
    layer_ = layer;
    layerMixtures_ = {};
  }

  // Copies the mixtures of `batch`'s voxels on the recorded layer. The
  // preview renders a single layer, so the slab's window is the slice's.
  void record(const engine::VolumeBatch& batch, const engine::MixtureGrid& grid);

  // The recorded layer (width*height voxels; empty if nothing was inside).
  engine::MixtureGrid take() { return std::move(layerMixtures_); }

 private:
  int layer_ = -1;
  std::atomic<int> capacity_ = 1;  // stages may be made on several threads
  engine::MixtureGrid layerMixtures_;
  std::int32_t columns_ = 0;
};

}  // namespace openfab::ui
