#pragma once
// Error carried by a run of cells (a row buffer or the inter-layer plane of
// error diffusion): one float per material channel.
//
// A print of a few materials (up to kMaxDenseChannels, nearly every print)
// is *dense*: a voxel reads, clears and adds every channel of a cell, a
// fixed, branch-free handful of floats. A print of more materials is
// *sparse*: each cell also keeps a bit mask of the channels that may be
// nonzero (values outside it are always zero), so a voxel touches only the
// channels that reached it - one or two - rather than every channel the
// print uses (24 on a plate of mixed parts). Both give the same sums: a
// channel the mask leaves out holds zero, and adding zero changes nothing.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace openfab::dither {

using ChannelMask = std::uint64_t;  // bit c = channel c; a world has at most 64 materials

class ErrorCells {
 public:
  static constexpr int kMaxDenseChannels = 4;
  static bool isDense(int channels) { return channels <= kMaxDenseChannels; }
  static std::size_t bytesPerCell(std::size_t channels) {
    return channels * sizeof(float) + (isDense(int(channels)) ? 0 : sizeof(ChannelMask));
  }

  // `cells` cells of `channels` channels, all zero, holding no spare capacity.
  void reset(std::size_t cells, int channels);
  // Grows every cell to `channels` channels, keeping its values.
  void widen(int channels);
  std::size_t heldBytes() const { return values_.capacity() * sizeof(float) + masks_.capacity() * sizeof(ChannelMask); }

  // Dense cells: channel c of cell k at data()[k * channels + c].
  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }

  // Sparse cells: e[c] += value of c, for the channels in the cell's mask,
  // and clears the cell. Returns the mask.
  ChannelMask drainInto(std::size_t cell, float* e) {
    const ChannelMask mask = masks_[cell];
    masks_[cell] = 0;
    float* v = &values_[cell * channels_];
    for (ChannelMask b = mask; b; b &= b - 1) {
      const int c = std::countr_zero(b);
      e[c] += v[c];
      v[c] = 0;
    }
    return mask;
  }
  // Adds w * values[i] to channel list[i], i < n (the bits of `mask`).
  void add(std::size_t cell, ChannelMask mask, const int* list, const float* values, int n, float w) {
    masks_[cell] |= mask;
    float* v = &values_[cell * channels_];
    for (int i = 0; i < n; ++i) v[list[i]] += w * values[i];
  }
  // Sets the cell to w * values[i] in channel list[i], i < n (the bits of
  // `mask`), and zero elsewhere.
  void assign(std::size_t cell, ChannelMask mask, const int* list, const float* values, int n, float w) {
    clear(cell);
    add(cell, mask, list, values, n, w);
  }

  // Either kind: zeroes the cell, or cells [begin, end).
  void clear(std::size_t cell);
  void clear(std::size_t begin, std::size_t end);
  // The 3x3 binomial sum (1 2 1 by 1 2 1, not normalised) of a row of
  // cells, in two passes, the gather form of every cell sending to its 3x3
  // neighbours. Along the row, once per row: cell k becomes
  // (p[k] + p[k+2]) + 2 p[k+1] of the row `padded`, which has a cell of
  // padding either side (cells_ + 2 cells). Across rows: cells [to, to +
  // n) become (lower + upper) + 2 middle of the row sums' cells [0, n).
  // The doublings are exact, so the sums do not depend on the split, and
  // each row's sums serve the three rows around it.
  void setRowSums(const ErrorCells& padded);
  void setColumnSums(std::size_t to, std::size_t n, const ErrorCells& lower, const ErrorCells& middle,
                     const ErrorCells& upper);

 private:
  std::size_t cells_ = 0;
  int channels_ = 0;
  std::vector<float> values_;      // cell * channels_ + c
  std::vector<ChannelMask> masks_;  // sparse cells only
};

}  // namespace openfab::dither
