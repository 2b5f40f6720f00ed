#include "core/dither/material_channels.h"

namespace openfab::dither {

bool MaterialChannels::addFrom(const engine::MixtureGrid& mixtures) {
  const int before = count();
  for (std::size_t v = 0; v < mixtures.voxelCount(); ++v)
    for (engine::MaterialSlot s : mixtures.materials(v))
      if (channel_[s] < 0) {
        channel_[s] = count();
        slots_.push_back(s);
      }
  return count() != before;
}

}  // namespace openfab::dither
