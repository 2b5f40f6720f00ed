#pragma once
// The dither stage (thesis §4.6): turns each voxel's material mixture into a
// single material. The engine calls ditherSlab once per slab, in printer
// order; a Ditherer may carry state (error diffusion windows) from one slab
// to the next but must keep it bounded by a few layers, never the print.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/engine/mixture.h"
#include "core/world/fab_world.h"

namespace openfab::dither {

// Shape of the slab handed to the ditherer: voxel v = (z*ny + y)*nx + x with
// z local to the slab; `firstLayer` is the slab's global layer index.
struct SlabShape {
  int nx = 0, ny = 0, nz = 0;
  int firstLayer = 0;
};

class Ditherer {
 public:
  virtual ~Ditherer() = default;
  virtual std::string name() const = 0;
  // Writes one palette slot per voxel into `slots` (size nx*ny*nz).
  virtual void ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                          std::span<std::uint8_t> slots) = 0;
  // Extra bytes this ditherer holds for a slab of this shape (budgeting).
  virtual std::size_t bytesFor(const SlabShape& shape) const { return 0; }
  // Slabs must start and end at global layers that are multiples of this
  // (the top of the print excepted): 3D tiles span that many layers.
  virtual int layerMultiple() const { return 1; }
};

// Threshold dithering: every voxel takes the material with the largest
// quantity (the paper's 1x1 threshold; exact for single-material voxels).
class ThresholdDitherer final : public Ditherer {
 public:
  std::string name() const override { return "threshold"; }
  void ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                  std::span<std::uint8_t> slots) override;
};

// The material with the largest quantity in voxel v (0 for void); ties go
// to the lower palette slot.
engine::MaterialSlot largestShare(const engine::MixtureGrid& mixtures, std::size_t v);

// The names makeDitherer knows, in the order a user would try them.
const std::vector<std::string>& ditherMethods();

// Creates a ditherer by name: "threshold", "floyd-steinberg" (per layer),
// "error-diffusion-3d" (across layers too), "blue-noise" (ordered) or
// "tiles" (the world's render.tiles). Throws InputError listing the known
// names for an unknown one.
std::unique_ptr<Ditherer> makeDitherer(const std::string& name, const world::FabWorld& world);

}  // namespace openfab::dither
