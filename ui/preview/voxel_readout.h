#pragma once
// The hover readout of the slice view: where the voxel is (voxel indices
// in the build volume and millimetres), the material the dither chose, and
// the mixture before dithering.
#include <QString>

#include "ui/preview/slice_result.h"

namespace openfab::ui {

// `x`, `y` are slice pixel coordinates inside `slice`.
QString voxelReadout(const SliceResult& slice, int x, int y);

}  // namespace openfab::ui
