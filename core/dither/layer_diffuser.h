#pragma once
// One layer of vector error diffusion, scanned serpentine row by row (see
// error_diffusion_ditherer.h for the method and the void rule). Per voxel
// the work is proportional to the channels that reached it and the
// voxel's own materials, never to the number of channels of the print:
// the error a voxel sends is nonzero only in its own channels (the rest
// went to the debt), and ErrorCells tracks which channels each cell holds.
// Tap weights, renormalised over non-void neighbours and the layer's
// edges, come from tables built once, so no voxel divides.
//
// A LayerDiffuser holds the row buffers of one layer in flight, about
// 4 * nx * ErrorCells::bytesPerCell(channels) bytes; rows of a layer may be
// run in several calls (the 3D wavefront runs them band by band).
#include <cstdint>
#include <vector>

#include "core/dither/error_cells.h"
#include "core/dither/material_channels.h"

namespace openfab::dither {

class LayerDiffuser {
 public:
  static constexpr int kRowBuffers = 4;  // in-layer: this row, next row; Volume: pending for both

  // `plane` null: Layer mode (Floyd-Steinberg in the layer only). Otherwise
  // Volume mode: `plane` holds, per cell of the layer, the error sent up
  // from the layer below; each cell is overwritten right after it is read
  // with the error this layer sends up.
  LayerDiffuser(const engine::MixtureGrid& mixtures, const MaterialChannels& channels, int nx, int ny,
                ErrorCells* plane);

  // Starts the layer whose voxels begin at `base` in the grid. `debt` (one
  // float per channel) holds error that found no voxel able to take it; it
  // is read and left for whoever continues it. `out` receives nx*ny slots.
  void begin(std::size_t base, int globalLayer, float* debt, std::uint8_t* out);
  // Diffuses rows [y0, y1) of the layer begun last; rows must come in order.
  void rows(int y0, int y1);

 private:
  // Templates: the mode and the scan direction are fixed per row, and the
  // per-voxel branches on them cost ~15 % of the scan.
  template <bool kVolume>
  void scan(int y0, int y1);
  template <bool kVolume, int kDir>
  engine::MaterialSlot visit(int x, int y);
  template <bool kVolume, int kDir>
  void spread(int x, int y, ChannelMask own, const int* list, const float* sent, int n);
  bool solid(std::size_t cell) const { return mix_.size(base_ + cell) > 0; }

  const engine::MixtureGrid& mix_;
  const MaterialChannels& channels_;
  int nx_, ny_;
  ErrorCells* plane_;
  // In-layer taps (ahead, behind-below, below, ahead-below), by the mask of
  // which of them are non-void.
  float layerWeight_[16][4];
  // Taps to the next layer's 3x3 cells, by [any in-layer tap non-void]
  // [x inside on the left | right << 1][same for y].
  float upWeight_[2][4][4][9];
  ErrorCells cur_, next_, pendCur_, pendNext_;
  std::vector<float> e_;  // corrected error of the voxel being visited; zero between voxels
  std::size_t base_ = 0;
  int layer_ = 0;
  float* debt_ = nullptr;
  std::uint8_t* out_ = nullptr;
};

}  // namespace openfab::dither
