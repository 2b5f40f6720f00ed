#pragma once
// Error carried by a run of cells (a row buffer or the inter-layer plane of
// error diffusion): one float per material channel, plus a bit mask per
// cell of the channels that may be nonzero. Values outside a cell's mask
// are always zero, so a voxel reads, moves and clears only the channels
// that reached it - one or two in a typical print - rather than every
// channel the print uses (24 on a plate of mixed parts).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace openfab::dither {

using ChannelMask = std::uint64_t;  // bit c = channel c; a world has at most 64 materials

class ErrorCells {
 public:
  static std::size_t bytesPerCell(std::size_t channels) { return channels * sizeof(float) + sizeof(ChannelMask); }

  // `cells` cells of `channels` channels, all zero, holding no spare capacity.
  void reset(std::size_t cells, int channels);
  // Grows every cell to `channels` channels, keeping its values.
  void widen(int channels);
  std::size_t heldBytes() const { return values_.capacity() * sizeof(float) + masks_.capacity() * sizeof(ChannelMask); }

  // e[c] += value of c, for the channels in the cell's mask, and clears the
  // cell. Returns the mask.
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
  // Moves cell `from` of `src` into cell `to` of this, which must be clear.
  void moveFrom(std::size_t to, ErrorCells& src, std::size_t from) {
    const ChannelMask mask = src.masks_[from];
    if (!mask) return;
    src.masks_[from] = 0;
    masks_[to] = mask;
    float* dst = &values_[to * channels_];
    float* v = &src.values_[from * channels_];
    for (ChannelMask b = mask; b; b &= b - 1) {
      const int c = std::countr_zero(b);
      dst[c] = v[c];
      v[c] = 0;
    }
  }

 private:
  int channels_ = 0;
  std::vector<float> values_;  // cell * channels_ + c
  std::vector<ChannelMask> masks_;
};

}  // namespace openfab::dither
