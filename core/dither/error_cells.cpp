#include "core/dither/error_cells.h"

#include <algorithm>

namespace openfab::dither {

void ErrorCells::reset(std::size_t cells, int channels) {
  cells_ = cells;
  channels_ = channels;
  values_.assign(cells * channels, 0.f);
  values_.shrink_to_fit();
  masks_.assign(isDense(channels) ? 0 : cells, 0);
  masks_.shrink_to_fit();
}

void ErrorCells::widen(int channels) {
  if (channels == channels_) return;
  std::vector<float> wider(cells_ * channels, 0.f);
  for (std::size_t i = 0; i < cells_; ++i) std::copy_n(&values_[i * channels_], channels_, &wider[i * channels]);
  values_ = std::move(wider);
  // Dense cells becoming sparse: every old channel may hold error. A mask
  // wider than the nonzero channels only costs a few reads of zeros.
  if (isDense(channels_) && !isDense(channels)) masks_.assign(cells_, (ChannelMask(1) << channels_) - 1);
  channels_ = channels;
}

void ErrorCells::clear(std::size_t cell) {
  float* v = &values_[cell * channels_];
  if (isDense(channels_)) {
    std::fill_n(v, channels_, 0.f);
    return;
  }
  for (ChannelMask b = masks_[cell]; b; b &= b - 1) v[std::countr_zero(b)] = 0;
  masks_[cell] = 0;
}

void ErrorCells::clear(std::size_t begin, std::size_t end) {
  if (isDense(channels_)) {
    std::fill(values_.begin() + begin * channels_, values_.begin() + end * channels_, 0.f);
    return;
  }
  for (std::size_t cell = begin; cell < end; ++cell) clear(cell);
}

void ErrorCells::setRowSums(const ErrorCells& padded) {
  const int C = channels_;
  if (isDense(C)) {
    float* __restrict out = values_.data();
    const float* __restrict r = padded.values_.data() + C;
    for (std::size_t i = 0; i < cells_ * C; ++i) out[i] = (r[i - C] + r[i + C]) + 2 * r[i];
    return;
  }
  for (std::size_t k = 0; k < cells_; ++k) {
    const ChannelMask* m = &padded.masks_[k + 1];
    const ChannelMask mask = m[-1] | m[0] | m[1];
    clear(k);
    masks_[k] = mask;
    float* out = &values_[k * C];
    const float* r = &padded.values_[(k + 1) * C];
    for (ChannelMask b = mask; b; b &= b - 1) {
      const int ch = std::countr_zero(b);
      out[ch] = (r[ch - C] + r[ch + C]) + 2 * r[ch];
    }
  }
}

void ErrorCells::setColumnSums(std::size_t to, std::size_t n, const ErrorCells& lower, const ErrorCells& middle,
                               const ErrorCells& upper) {
  const int C = channels_;
  if (isDense(C)) {
    float* __restrict out = &values_[to * C];
    const float* __restrict a = lower.values_.data();
    const float* __restrict b = middle.values_.data();
    const float* __restrict c = upper.values_.data();
    for (std::size_t i = 0; i < n * C; ++i) out[i] = (a[i] + c[i]) + 2 * b[i];
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const ChannelMask mask = lower.masks_[k] | middle.masks_[k] | upper.masks_[k];
    clear(to + k);
    masks_[to + k] = mask;
    float* out = &values_[(to + k) * C];
    const float* a = &lower.values_[k * C];
    const float* b = &middle.values_[k * C];
    const float* c = &upper.values_[k * C];
    for (ChannelMask m = mask; m; m &= m - 1) {
      const int ch = std::countr_zero(m);
      out[ch] = (a[ch] + c[ch]) + 2 * b[ch];
    }
  }
}

}  // namespace openfab::dither
