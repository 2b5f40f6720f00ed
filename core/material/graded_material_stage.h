#pragma once
// A property field as an engine volume stage: every voxel of the object
// becomes the mixture (soft slot 1 - f, hard slot f) with f the field's
// hard share at the voxel centre (printer millimetres), which the dither
// stage then turns into single materials. This is how a fab world grades
// an object between two printer materials without writing a fablet.
#include "core/engine/volume_stage.h"
#include "core/material/property_field.h"

namespace openfab::material {

class GradedMaterialStage final : public engine::VolumeStage {
 public:
  GradedMaterialStage(PropertyField field, engine::MaterialSlot soft, engine::MaterialSlot hard)
      : field_(std::move(field)), soft_(soft), hard_(hard) {}

  int maxMaterials() const override { return 2; }
  std::uint64_t possibleSlots() const override { return engine::slotBit(soft_) | engine::slotBit(hard_); }
  void evaluate(const engine::VolumeBatch& batch, engine::MixtureGrid& out) override;

 private:
  PropertyField field_;
  engine::MaterialSlot soft_, hard_;
};

}  // namespace openfab::material
