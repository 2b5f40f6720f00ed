#pragma once
// One previewed layer: the dithered palette slots the printer would get and
// the material mixtures the volume phase produced before dithering, over
// the print's x/y window at full printer resolution.
#include <cstdint>
#include <vector>

#include "core/engine/mixture.h"
#include "core/world/printer.h"

namespace openfab::ui {

struct SliceResult {
  int layer = 0;         // 0-based global layer index
  int layerCount = 0;    // layers in the whole print
  int width = 0;         // voxels along x
  int height = 0;        // voxels along y
  std::int64_t originColumn = 0;  // build-volume voxel of slice pixel (0, 0)
  std::int64_t originRow = 0;
  world::Printer printer;            // palette: slot k is printer.materials[k-1]
  std::vector<std::uint8_t> slots;   // width*height, row 0 at minimum y
  engine::MixtureGrid mixtures;      // width*height voxels, before dithering
  double seconds = 0;                // wall time of the render
  // The preview generation (world state) it shows; see SlicePreview.
  std::uint64_t generation = 0;

  std::size_t pixel(int x, int y) const { return std::size_t(y) * width + x; }
};

}  // namespace openfab::ui
