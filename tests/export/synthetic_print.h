#pragma once
// Synthetic prints for exporter tests: a voxel volume of palette slots built
// from simple solids, fed to a sink slab by slab exactly as the engine
// would, so the exporters are tested without the rest of the pipeline.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/output/slice_sink.h"

namespace openfab::exporter::testing {

struct SyntheticPrint {
  output::PrintInfo info;
  std::vector<std::uint8_t> voxels;  // layer-major, then row-major
  std::span<const std::uint8_t> layer(int z) const {
    return {voxels.data() + std::size_t(z - info.firstLayer) * info.width * info.height,
            std::size_t(info.width) * info.height};
  }
  // Voxels of each palette slot (index = slot).
  std::vector<std::int64_t> slotCounts() const;
};

// A printer with materials "Red" (slot 1), "Black" (slot 2, colour 0,0,0)
// and a support material (slot 3), at the given resolution.
world::Printer testPrinter(double dpi = 254, double layerMm = 0.1);

// w x h x layers voxels; slotAt(x, y, z) gives each voxel's slot.
SyntheticPrint makePrint(int width, int height, int layers,
                         const std::function<std::uint8_t(int, int, int)>& slotAt,
                         world::Printer printer = testPrinter());

// A sphere of slot 1 with a box of slot 2 inside it and a detached torus-
// like ring of slot 2 next to it: nested, touching and separate parts.
SyntheticPrint makeTwoMaterialPrint(int size = 24);

// Feeds the print in slabs of `slabLayers`, starting at `fromLayer` (as the
// engine does after resumeFromLayer()). With `stopAfterSlabs` >= 0 it stops
// after that many slabs and never calls finish() (a simulated crash).
void feed(output::SliceSink& sink, const SyntheticPrint& print, int slabLayers, bool callBegin = true,
          int stopAfterSlabs = -1);

}  // namespace openfab::exporter::testing
