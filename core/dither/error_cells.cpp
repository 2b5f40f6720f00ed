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

void ErrorCells::setBinomial(std::size_t to, std::size_t n, const ErrorCells& lower, const ErrorCells& middle,
                             const ErrorCells& upper, std::size_t from) {
  const int C = channels_;
  // Along x first: x-1 + x+1 + 2x, then across rows the same way; the
  // doublings are exact, so the sums do not depend on how they are split.
  auto row = [C](const float* r, std::size_t i) { return (r[i - C] + r[i + C]) + 2 * r[i]; };
  if (isDense(C)) {
    float* __restrict out = &values_[to * C];
    const float* __restrict a = &lower.values_[from * C];
    const float* __restrict b = &middle.values_[from * C];
    const float* __restrict c = &upper.values_[from * C];
    for (std::size_t i = 0; i < n * C; ++i) out[i] = (row(a, i) + row(c, i)) + 2 * row(b, i);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t f = from + k;
    ChannelMask mask = 0;
    for (const ErrorCells* r : {&lower, &middle, &upper}) mask |= r->masks_[f - 1] | r->masks_[f] | r->masks_[f + 1];
    clear(to + k);
    masks_[to + k] = mask;
    float* out = &values_[(to + k) * C];
    const float* a = &lower.values_[f * C];
    const float* b = &middle.values_[f * C];
    const float* c = &upper.values_[f * C];
    for (ChannelMask m = mask; m; m &= m - 1) {
      const std::size_t ch = std::countr_zero(m);
      out[ch] = (row(a, ch) + row(c, ch)) + 2 * row(b, ch);
    }
  }
}

}  // namespace openfab::dither
