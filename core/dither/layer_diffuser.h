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
// kRowBuffers * nx * ErrorCells::bytesPerCell(channels) bytes, and the
// gathered inputs of kInputRows rows (inputBytes); rows of a layer may be
// run in several calls (the 3D wavefront runs them band by band).
#include <cstdint>
#include <vector>

#include "core/dither/error_cells.h"
#include "core/dither/material_channels.h"

namespace openfab::dither {

// What one layer sends up to the next (Volume mode): a cell per (x, y) of
// the layer, and per row whether all its cells are zero, so that rows
// under void cost nothing to read or write.
struct ErrorPlane {
  ErrorCells cells;
  std::vector<std::uint8_t> zeroRows;
  void reset(int nx, int ny, int channels) {
    cells.reset(std::size_t(nx) * ny, channels);
    zeroRows.assign(ny, 1);
  }
  std::size_t heldBytes() const { return cells.heldBytes() + zeroRows.capacity(); }
};

class LayerDiffuser {
 public:
  // In-layer: this row, next row; Volume: also what the last three rows
  // send up, their sums along x, and a row of zeros.
  static constexpr int kRowBuffers = 9;
  // Dense: rows' inputs are gathered a band at a time, into row slot
  // y % kInputRows; in Layer mode the next band is gathered on another
  // core, if one is free, while this band is scanned.
  static constexpr int kGatherBand = 8;
  static constexpr int kInputRows = 2 * kGatherBand;
  // The bytes of those slots for a row of nx voxels and `channels`
  // channels (zero for a sparse print, which gathers nothing).
  static std::size_t inputBytes(int nx, int channels);

  // `plane` null: Layer mode (Floyd-Steinberg in the layer only). Otherwise
  // Volume mode: `plane` holds, per cell of the layer, the error sent up
  // from the layer below; a row is overwritten with what this layer sends
  // up once this layer has read it and finished the row after it.
  LayerDiffuser(const engine::MixtureGrid& mixtures, const MaterialChannels& channels, int nx, int ny,
                ErrorPlane* plane);

  // Starts the layer whose voxels begin at `base` in the grid. `debt` (one
  // float per channel) holds error that found no voxel able to take it; it
  // is read and left for whoever continues it. `out` receives nx*ny slots.
  void begin(std::size_t base, int globalLayer, float* debt, std::uint8_t* out);
  // Diffuses rows [y0, y1) of the layer begun last; rows must come in order.
  void rows(int y0, int y1);

 private:
  // Templates: the mode and the scan direction are fixed per row, and the
  // per-voxel branches on them cost ~15 % of the scan. kDense is the
  // channel count of a dense print (ErrorCells), 0 for a sparse one.
  template <int kDense>
  void scanChannels(int y0, int y1);
  template <bool kVolume, int kDense>
  void scan(int y0, int y1);
  // `row`: the row's output slots. Restrict: a byte store may alias
  // anything, and without it every member was reloaded after each voxel's.
  template <bool kVolume, int kDir, int kDense>
  void scanRow(int y, float* debt, std::uint8_t* __restrict row);
  // Dense: the rows' inputs, which do not depend on the error (each
  // voxel's shares by channel, its channels, its solid taps), gathered
  // before their scan, so that the scan is the error's arithmetic alone
  // (2.2x faster than gathering voxel by voxel).
  template <int C>
  void gatherRows(int y0, int y1);
  template <int kDir, int C>
  void gatherRow(int y);
  // Dense: the solid voxels [lo, hi) of row y, or the void ones.
  template <bool kVolume, int kDir, int C>
  void scanSolid(int y, int lo, int hi, float* debt, std::uint8_t* __restrict row);
  template <bool kVolume, int kDir, int C>
  void skipVoid(int y, int lo, int hi, float* debt);
  // Dense: from void voxel x of a row's `own`, the next voxel along kDir
  // (up to `end`, exclusive) that may be solid.
  template <int kDir>
  static int voidRunEnd(const std::uint8_t* own, int x, int end);
  // Sparse: one voxel, and what it sends.
  template <bool kVolume, int kDir>
  engine::MaterialSlot visit(int x, int y, float* debt);
  template <bool kVolume, int kDir>
  void spread(int x, int y, ChannelMask own, const int* list, const float* sent, int n, float* debt);
  // Which in-layer taps of voxel (x, y) are solid: bit t for
  // kLayerTaps[t] (ahead, behind-below, below, ahead-below).
  template <int kDir>
  int tapsOf(int x, int y) const;
  // Volume: after row y, writes the plane rows this layer has finished
  // sending to (row y-1, and row y after the last row).
  void sendUp(int y);
  bool solid(std::size_t cell) const { return mix_.size(base_ + cell) > 0; }

  const engine::MixtureGrid& mix_;
  const MaterialChannels& channels_;
  int nx_, ny_;
  ErrorPlane* plane_;
  // In-layer taps (ahead, behind-below, below, ahead-below), by the mask of
  // which of them are non-void.
  float layerWeight_[16][4];
  // What a voxel sends up per unit of binomial weight, by [any in-layer tap
  // non-void][x inside on the left | right << 1][same for y].
  float upScale_[2][4][4];
  // This row and the next: a cell of padding either side (cell x + 1 is
  // voxel x), where dense voxels at the row's ends send zero.
  ErrorCells cur_, next_;
  // Volume: what row y sends up, in up_[y % 3], one cell of padding either
  // side, and whether any voxel of it sent anything; once the row is done,
  // its sums along x in across_[y % 3] (ErrorCells::setRowSums). zero_
  // stands for the rows outside the layer.
  ErrorCells up_[3], across_[3], zero_;
  bool upSent_[3] = {};
  // Dense: whether up_[i] is known to be all zero (skipVoid clears it
  // only if not).
  bool upZero_[3] = {true, true, true};
  std::vector<float> e_;  // sparse: corrected error of the voxel being visited; zero between voxels
  // Dense: gatherRow's inputs, per voxel x of row slot s (y % kInputRows).
  std::vector<float> shares_;          // (s * nx + x) * channels + c: the voxel's share of channel c
  std::vector<std::uint8_t> own_;      // s * nx + x; bit c: the voxel holds channel c; zero: void
  std::vector<std::uint8_t> taps_;     // s * nx + x; tapsOf
  std::uint8_t voidRow_[kInputRows] = {};  // slot s: no solid voxel in the row (nothing gathered)
  std::size_t base_ = 0;
  int layer_ = 0;
  float* debt_ = nullptr;
  std::uint8_t* out_ = nullptr;
};

}  // namespace openfab::dither
