#include "core/export/export_limits.h"

#include <cmath>

#include "core/common/error.h"

namespace openfab::exporter {

void checkImageSize(const std::string& where, std::int64_t width, std::int64_t height) {
  if (width < 1 || height < 1)
    throw InputError(where, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is empty");
  if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
    throw InputError(where, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the PNG limit of " + std::to_string(kMaxImageSide) +
                                " pixels per side and " + std::to_string(kMaxImagePixels) +
                                " pixels per image");
}

void checkPrintableVolume(const world::Printer& printer, const std::string& where) {
  std::int64_t voxels[3];
  for (int axis = 0; axis < 3; ++axis)
    voxels[axis] = static_cast<std::int64_t>(std::ceil(printer.buildVolumeMm[axis] / printer.voxelSizeMm(axis)));
  checkImageSize(where + ".resolution (build volume slice)", voxels[0], voxels[1]);
  if (voxels[2] > kMaxLayers)
    throw InputError(where + ".resolution.layerThicknessMm",
                     std::to_string(voxels[2]) + " layers exceed the limit of " + std::to_string(kMaxLayers));
}

}  // namespace openfab::exporter
