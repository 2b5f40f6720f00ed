#pragma once
// The volume stages OpenFab has built in, as one engine::StageFactory:
// constant materials and property-field grading. Fablet objects need the
// fablet runtime's factory instead.
#include "core/engine/placed_object.h"

namespace openfab::material {

std::unique_ptr<engine::VolumeStage> makeStandardStage(const world::FabWorld& world, const world::Object& object,
                                                       std::optional<int> materialId);

}  // namespace openfab::material
