#include "ui/preview/render_slice.h"

#include "core/engine/render.h"
#include "ui/preview/mixture_recorder.h"
#include "ui/preview/slice_capture_sink.h"

namespace openfab::ui {

int printLayerCount(const world::FabWorld& world, const engine::StageFactory& stages) {
  const auto placed = engine::placeObjects(world, engine::frameOf(world.printer), stages);
  return int(engine::printExtent(placed).layerCount());
}

SliceResult renderSlice(const world::FabWorld& world, int layer, const engine::StageFactory& stages,
                        const CancelToken& cancel) {
  SliceResult result;
  result.layer = layer;
  MixtureRecorder recorder(layer);
  engine::RenderOptions options;
  options.layers = std::make_pair(layer, layer);
  options.cancel = &cancel;
  options.stages = recorder.wrap(stages);
  options.jobName = "preview";
  SliceCaptureSink sink(result);
  engine::render(world, options, sink);
  result.mixtures = recorder.take();
  return result;
}

}  // namespace openfab::ui
