#include "core/material/standard_stages.h"

#include "core/material/graded_material_stage.h"
#include "core/material/property_field_json.h"

namespace openfab::material {

std::unique_ptr<engine::VolumeStage> makeStandardStage(const world::FabWorld& world, const world::Object& object,
                                                       std::optional<int> materialId) {
  if (!materialId && object.graded) {
    const std::string where = (world.file.empty() ? std::string("fab world") : world.file.string()) + ": object '" +
                              object.name + "' field 'graded.field'";
    return std::make_unique<GradedMaterialStage>(
        fromJson(object.graded->field, where),
        static_cast<engine::MaterialSlot>(world.printer.slotOf(object.graded->softMaterialId)),
        static_cast<engine::MaterialSlot>(world.printer.slotOf(object.graded->hardMaterialId)));
  }
  return engine::makeConstantStage(world, object, materialId);
}

}  // namespace openfab::material
