#pragma once
// Dense channel numbers for the palette slots a print actually uses. Error
// buffers and quality counters hold one value per channel rather than per
// palette slot, so a two-material print carries 2 floats per cell, not 64.
// Channels are numbered in order of first appearance, which is the same on
// every run for the same input.
#include <array>
#include <cstdint>
#include <vector>

#include "core/engine/mixture.h"

namespace openfab::dither {

class MaterialChannels {
 public:
  MaterialChannels() { channel_.fill(-1); }

  int count() const { return int(slots_.size()); }
  // Channel of `slot`, or -1 if the slot has not been seen.
  int channelOf(engine::MaterialSlot slot) const { return channel_[slot]; }
  engine::MaterialSlot slotOf(int channel) const { return slots_[channel]; }
  // Adds every slot used in the grid; returns true if any was new.
  bool addFrom(const engine::MixtureGrid& mixtures);

 private:
  std::array<int, engine::kMaxMaterialsPerWorld + 1> channel_;
  std::vector<engine::MaterialSlot> slots_;
};

}  // namespace openfab::dither
