#include "ui/preview/preview_session.h"

#include "ui/preview/slice_capture_sink.h"

namespace openfab::ui {

int printLayerCount(const world::FabWorld& world) {
  // The extent is geometry only. Placeholder stages spare making the real
  // ones (a fablet's kernels, uniforms, textures and nearest-surface data)
  // just to count layers; the session makes those.
  const engine::StageFactory placeholder = [](const world::FabWorld&, const world::Object&, std::optional<int>) {
    return std::unique_ptr<engine::VolumeStage>(std::make_unique<engine::ConstantMaterialStage>(engine::MaterialSlot(0)));
  };
  const auto placed = engine::placeObjects(world, engine::frameOf(world.printer), placeholder);
  return int(engine::printExtent(placed).layerCount());
}

engine::RenderOptions PreviewSession::options(const engine::StageFactory& stages, MixtureRecorder& recorder,
                                              const CancelToken& cancel) {
  engine::RenderOptions o;
  o.cancel = &cancel;
  o.stages = recorder.wrap(stages);
  o.jobName = "preview";
  o.qualityReport = false;
  return o;
}

PreviewSession::PreviewSession(const world::FabWorld& world, const engine::StageFactory& stages,
                               const CancelToken& cancel)
    : print_(world, options(stages, recorder_, cancel)) {}

SliceResult PreviewSession::renderSlice(int layer, const CancelToken& cancel) {
  SliceResult result;
  result.layer = layer;
  recorder_.record(layer);
  SliceCaptureSink sink(result);
  print_.render(std::make_pair(layer, layer), sink, &cancel);
  result.mixtures = recorder_.take();
  return result;
}

}  // namespace openfab::ui
