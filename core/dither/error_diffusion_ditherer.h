#pragma once
// Vector error diffusion over the materials of a mixture (thesis §6.1,
// Dither), in two modes:
//
//  - Layer ("floyd-steinberg"): Floyd-Steinberg in each layer, serpentine,
//    with a sliding window of two rows per layer. Layers are independent,
//    so a slab's layers run in parallel.
//  - Volume ("error-diffusion-3d"): 3/4 of each voxel's error goes to the
//    Floyd-Steinberg neighbours in its layer and 1/4 to the 3x3 voxels of
//    the next layer (weights 4 centre, 2 edge, 1 corner, /16), which breaks
//    up the per-layer streaks the thesis mentions. Only ONE layer-sized
//    error plane is kept between layers and slabs, whatever the print's
//    height. A slab's layers run as a wavefront, two layers in flight
//    (layer_wavefront.h).
//
// Each voxel takes, among the materials of its own mixture, the one with
// the largest corrected quantity (quantity + carried error); the error of
// every material channel is carried on. Choosing only among the voxel's own
// materials keeps a single-material object single-material even next to a
// graded one.
//
// Void rule: void voxels neither receive nor emit error. Within a layer a
// voxel's error is shared among its non-void neighbours (weights
// renormalised); with none, Volume mode sends it all to the next layer.
// Whether a voxel of the next layer is void is not known when error is sent
// (it may be in the next slab, and using it would make the output depend
// on the slab size), so error arriving at a void voxel - or at a voxel
// without that material - is not dropped but moved to a per-material
// "debt" that the next voxel in scan order holding the material absorbs.
// This keeps every material's total exact up to the last voxel's error and
// keeps the error of objects with different materials apart. The debt is
// per layer in Layer mode. In Volume mode what a layer leaves of it passes
// to the layer two above (kLayersInFlight), not the next one, so that two
// consecutive layers can run at once; the debt thus runs through the print
// in two interleaved chains.
//
// Serpentine direction alternates per row and per global layer, so the
// result is the same however the print is cut into slabs and however many
// threads run.
#include <array>
#include <vector>

#include "core/dither/ditherer.h"
#include "core/dither/error_cells.h"
#include "core/dither/layer_diffuser.h"
#include "core/dither/layer_wavefront.h"
#include "core/dither/material_channels.h"

namespace openfab::dither {

enum class DiffusionMode { Layer, Volume };

class ErrorDiffusionDitherer final : public Ditherer {
 public:
  // `expectedMaterials` only sizes bytesFor() before the first slab.
  explicit ErrorDiffusionDitherer(DiffusionMode mode, int expectedMaterials = 2);

  std::string name() const override;
  void ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                  std::span<std::uint8_t> slots) override;
  std::size_t bytesFor(const SlabShape& shape) const override;
  // Bytes of carried state held now (the inter-layer plane in Volume mode).
  std::size_t heldBytes() const { return plane_.heldBytes(); }

 private:
  void preparePlane(const SlabShape& shape);
  void ditherLayers(const engine::MixtureGrid& mixtures, const SlabShape& shape, std::span<std::uint8_t> slots);
  void ditherVolume(const engine::MixtureGrid& mixtures, const SlabShape& shape, std::span<std::uint8_t> slots);

  DiffusionMode mode_;
  int expectedMaterials_;
  MaterialChannels channels_;
  // Volume mode: error sent to the next layer, one cell per (x, y).
  ErrorPlane plane_;
  // Volume mode: the debt (see the void rule) of global layer g is
  // debts_[g % kLayersInFlight], as layer g - kLayersInFlight left it.
  std::array<std::vector<float>, kLayersInFlight> debts_;
  int planeNx_ = 0, planeNy_ = 0, planeChannels_ = 0;
  int nextLayer_ = -1;  // global layer the plane's errors are meant for
};

}  // namespace openfab::dither
