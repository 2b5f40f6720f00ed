#include "core/dither/error_cells.h"

#include <algorithm>

namespace openfab::dither {

void ErrorCells::reset(std::size_t cells, int channels) {
  channels_ = channels;
  values_.assign(cells * channels, 0.f);
  values_.shrink_to_fit();
  masks_.assign(cells, 0);
  masks_.shrink_to_fit();
}

void ErrorCells::widen(int channels) {
  if (channels == channels_) return;
  std::vector<float> wider(masks_.size() * channels, 0.f);
  for (std::size_t i = 0; i < masks_.size(); ++i)
    std::copy_n(&values_[i * channels_], channels_, &wider[i * channels]);
  values_ = std::move(wider);
  channels_ = channels;
}

}  // namespace openfab::dither
