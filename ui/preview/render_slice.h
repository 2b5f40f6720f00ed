#pragma once
// Renders one layer of a fab world at full printer resolution with the
// streaming engine, for the preview. Throws InputError for bad input and
// CancelledError when `cancel` is set.
#include "core/common/cancel.h"
#include "core/engine/placed_object.h"
#include "core/world/fab_world.h"
#include "ui/preview/slice_result.h"

namespace openfab::ui {

// Layers of the whole print (build plate to the top of the highest object).
int printLayerCount(const world::FabWorld& world);

SliceResult renderSlice(const world::FabWorld& world, int layer, const engine::StageFactory& stages,
                        const CancelToken& cancel);

}  // namespace openfab::ui
