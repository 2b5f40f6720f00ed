#include <gtest/gtest.h>

#include "core/material/graded_material_stage.h"

namespace openfab::material {
namespace {

TEST(GradedMaterialStage, WritesTheFieldsHardShareAtVoxelCentres) {
  // A plane at x = 0 with a 2 mm linear boundary; voxels of 0.25 mm.
  PropertyField field;
  ControlFeature plane;
  plane.kind = ControlFeature::Kind::Plane;
  plane.vector = {1, 0, 0};
  plane.boundaryRadius = 2;
  field.features.push_back(plane);
  GradedMaterialStage stage(field, 3, 7);
  EXPECT_EQ(stage.maxMaterials(), 2);

  engine::SlabInfo slab;
  slab.columns = 6, slab.rows = 1, slab.layers = 1;
  slab.frame.voxelSizeMm = {0.25, 0.25, 0.25};
  const engine::VoxelSpan spans[] = {{0, 0, 1, 5}};
  engine::MixtureGrid out(slab.voxelCount(), 2);
  stage.evaluate({slab, spans}, out);
  EXPECT_EQ(out.size(0), 0);  // not in the span: stays void
  EXPECT_EQ(out.size(5), 0);
  for (int x = 1; x < 5; ++x) {
    const double share = 1 - (x + 0.5) * 0.25 / 2;  // linear fall-off from the plane
    ASSERT_EQ(out.size(x), 2);
    EXPECT_EQ(out.materials(x)[1], 7);
    EXPECT_NEAR(out.quantities(x)[1], share, 1e-6);
    EXPECT_NEAR(out.quantities(x)[0], 1 - share, 1e-6);
  }
}

}  // namespace
}  // namespace openfab::material
