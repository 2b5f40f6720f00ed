#include "core/dither/error_diffusion_ditherer.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/dither/layer_diffuser.h"

namespace openfab::dither {
namespace {

// Rows per wavefront band: a band of a 3600-voxel row is ~1 ms of work,
// so the rounds' synchronisation is noise, and the layer above starts only
// two bands behind.
constexpr int kBandRows = 8;

}  // namespace

ErrorDiffusionDitherer::ErrorDiffusionDitherer(DiffusionMode mode, int expectedMaterials)
    : mode_(mode), expectedMaterials_(std::max(1, expectedMaterials)) {}

std::string ErrorDiffusionDitherer::name() const {
  return mode_ == DiffusionMode::Layer ? "floyd-steinberg" : "error-diffusion-3d";
}

std::size_t ErrorDiffusionDitherer::bytesFor(const SlabShape& shape) const {
  const std::size_t C = std::max(channels_.count(), expectedMaterials_);
  const std::size_t row = std::size_t(shape.nx) * ErrorCells::bytesPerCell(C);
  const std::size_t inputs = LayerDiffuser::inputBytes(shape.nx, int(C));
  if (mode_ == DiffusionMode::Layer) return (2 * row + inputs) * std::size_t(std::max(1, shape.nz));
  return std::size_t(shape.ny) * (row + 1) + kLayersInFlight * (LayerDiffuser::kRowBuffers * row + inputs);
}

void ErrorDiffusionDitherer::preparePlane(const SlabShape& shape) {
  const int C = channels_.count();
  if (shape.nx != planeNx_ || shape.ny != planeNy_ || shape.firstLayer != nextLayer_) {
    // A new print, or layers skipped: errors from elsewhere do not apply.
    plane_.reset(shape.nx, shape.ny, C);
    for (auto& debt : debts_) debt.assign(C, 0.f);
  } else if (C != planeChannels_) {
    // A material appeared: widen every cell, keeping the carried errors.
    plane_.cells.widen(C);
    for (auto& debt : debts_) debt.resize(C, 0.f);
  }
  planeNx_ = shape.nx;
  planeNy_ = shape.ny;
  planeChannels_ = C;
}

void ErrorDiffusionDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                        std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  if (mixtures.voxelCount() != layer * shape.nz || slots.size() != layer * shape.nz)
    throw std::invalid_argument("ditherSlab: grid, shape and output sizes differ");
  channels_.addFrom(mixtures);
  if (channels_.count() == 0) {  // all void
    std::fill(slots.begin(), slots.end(), 0);
    nextLayer_ = -1;
    return;
  }
  if (mode_ == DiffusionMode::Layer)
    ditherLayers(mixtures, shape, slots);
  else
    ditherVolume(mixtures, shape, slots);
}

void ErrorDiffusionDitherer::ditherLayers(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                          std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  tbb::parallel_for(tbb::blocked_range<int>(0, shape.nz, 1), [&](const tbb::blocked_range<int>& r) {
    LayerDiffuser diffuser(mixtures, channels_, shape.nx, shape.ny, nullptr);
    std::vector<float> debt(channels_.count());
    for (int z = r.begin(); z != r.end(); ++z) {
      std::fill(debt.begin(), debt.end(), 0.f);  // layers are independent
      diffuser.begin(z * layer, shape.firstLayer + z, debt.data(), slots.data() + z * layer);
      diffuser.rows(0, shape.ny);
    }
  });
}

void ErrorDiffusionDitherer::ditherVolume(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                          std::span<std::uint8_t> slots) {
  preparePlane(shape);
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  // Slot g % kLayersInFlight serves global layer g: the layer it follows
  // has finished before g starts.
  std::vector<std::unique_ptr<LayerDiffuser>> diffusers;
  for (int i = 0; i < std::min(kLayersInFlight, shape.nz); ++i)
    diffusers.push_back(std::make_unique<LayerDiffuser>(mixtures, channels_, shape.nx, shape.ny, &plane_));
  runLayerWavefront(shape.nz, shape.ny, kBandRows, [&](int z, int y0, int y1) {
    const int g = shape.firstLayer + z;
    LayerDiffuser& d = *diffusers[z % kLayersInFlight];
    if (y0 == 0) d.begin(z * layer, g, debts_[g % kLayersInFlight].data(), slots.data() + z * layer);
    d.rows(y0, y1);
  });
  nextLayer_ = shape.firstLayer + shape.nz;
}

}  // namespace openfab::dither
