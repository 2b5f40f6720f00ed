#include "ui/preview/render_slice.h"

#include "core/engine/render.h"
#include "ui/preview/mixture_recorder.h"
#include "ui/preview/slice_capture_sink.h"

namespace openfab::ui {

int printLayerCount(const world::FabWorld& world) {
  // The extent is geometry only. Placeholder stages spare making the real
  // ones (a fablet's kernels, uniforms, textures and nearest-surface data)
  // just to count layers; renderSlice makes those.
  const engine::StageFactory placeholder = [](const world::FabWorld&, const world::Object&, std::optional<int>) {
    return std::unique_ptr<engine::VolumeStage>(std::make_unique<engine::ConstantMaterialStage>(engine::MaterialSlot(0)));
  };
  const auto placed = engine::placeObjects(world, engine::frameOf(world.printer), placeholder);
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
  options.qualityReport = false;
  SliceCaptureSink sink(result);
  engine::render(world, options, sink);
  result.mixtures = recorder.take();
  return result;
}

}  // namespace openfab::ui
