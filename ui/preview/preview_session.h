#pragma once
// One world state as the slice preview renders it: the print is placed
// once (stages, displaced boxes, support map; engine::PrintSession), and
// each slice then renders only its layer at full printer resolution with
// the streaming engine, the stages keeping their caches (nearest-surface
// cells, displaced patches) from one slice to the next. A slice's bytes
// are those of the same layer rendered alone.
#include <memory>

#include "core/common/cancel.h"
#include "core/engine/placed_object.h"
#include "core/engine/render.h"
#include "core/world/fab_world.h"
#include "ui/preview/mixture_recorder.h"
#include "ui/preview/slice_result.h"

namespace openfab::ui {

// Layers of the whole print from the meshes alone (build plate to the top
// of the highest object): cheap, before a session exists. A displaced
// surface can make the print taller; PreviewSession::layerCount is exact.
int printLayerCount(const world::FabWorld& world);

class PreviewSession {
 public:
  // Places the print; throws InputError for bad input and CancelledError
  // when `cancel` is set. `world` must outlive the session.
  PreviewSession(const world::FabWorld& world, const engine::StageFactory& stages, const CancelToken& cancel);

  int layerCount() const { return print_.layerCount(); }
  // Renders one layer (0-based). Throws as the constructor does.
  SliceResult renderSlice(int layer, const CancelToken& cancel);

 private:
  static engine::RenderOptions options(const engine::StageFactory& stages, MixtureRecorder& recorder,
                                       const CancelToken& cancel);
  MixtureRecorder recorder_;     // before print_: its stages report here
  engine::PrintSession print_;
};

}  // namespace openfab::ui
