#pragma once
// Test prints defined by a mixture function, dithered slab by slab the way
// the engine does it.
#include <functional>
#include <map>
#include <vector>

#include "core/dither/dither_quality.h"
#include "core/dither/ditherer.h"

namespace openfab::dither::testing {

struct Mixture {
  std::vector<engine::MaterialSlot> slots;
  std::vector<float> quantities;
};

struct TestPrint {
  int nx = 0, ny = 0, nz = 0;
  int capacity = 2;
  std::function<Mixture(int x, int y, int z)> mixture;
};

engine::MixtureGrid slabGrid(const TestPrint& print, int firstLayer, int layers);
// Dithers the whole print in slabs of `slabLayers`, feeding `quality` if set.
std::vector<std::uint8_t> ditherPrint(Ditherer& ditherer, const TestPrint& print, int slabLayers,
                                      DitherQuality* quality = nullptr);
// Target (sum of quantities) and achieved (voxel count) per palette slot.
struct Totals {
  std::map<int, double> target, achieved;
};
Totals totals(const TestPrint& print, const std::vector<std::uint8_t>& slots);

// A ball of radius 0.45*n graded from slot 1 at the bottom to slot 2 at the
// top, with slot 3 mixed in by x: three materials, void around it.
TestPrint gradedBall(int n);

// A build plate of 3 x 2 boxes with void between them: four graded pairs
// and two single-material boxes, eight materials in all (slots 3..10, the
// last pair sharing a material with each of the first two), capacity 16
// like a stage with many materials.
TestPrint partsPlate(int nx, int ny, int nz);

}  // namespace openfab::dither::testing
