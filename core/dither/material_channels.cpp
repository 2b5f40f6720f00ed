#include "core/dither/material_channels.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace openfab::dither {
namespace {

// Slots 0..64 as bits of two words.
struct SlotSet {
  std::uint64_t low = 0, high = 0;
  void add(engine::MaterialSlot s) { (s < 64 ? low : high) |= std::uint64_t(1) << (s & 63); }
  bool has(engine::MaterialSlot s) const { return ((s < 64 ? low : high) >> (s & 63)) & 1; }
};

}  // namespace

bool MaterialChannels::addFrom(const engine::MixtureGrid& mixtures) {
  // Nearly every slab brings no new material, so first find, in parallel,
  // which slots the grid uses (a union: the same whatever the split); only
  // a new one needs the ordered scan that numbers channels by first
  // appearance.
  const SlotSet used = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, mixtures.voxelCount(), 1 << 16), SlotSet{},
      [&](const tbb::blocked_range<std::size_t>& r, SlotSet set) {
        for (std::size_t v = r.begin(); v != r.end(); ++v)
          for (engine::MaterialSlot s : mixtures.materials(v)) set.add(s);
        return set;
      },
      [](SlotSet a, const SlotSet& b) {
        a.low |= b.low, a.high |= b.high;
        return a;
      });
  bool anyNew = false;
  for (int s = 1; s <= engine::kMaxMaterialsPerWorld; ++s) anyNew = anyNew || (used.has(engine::MaterialSlot(s)) && channel_[s] < 0);
  if (!anyNew) return false;
  for (std::size_t v = 0; v < mixtures.voxelCount(); ++v)
    for (engine::MaterialSlot s : mixtures.materials(v))
      if (channel_[s] < 0) {
        channel_[s] = count();
        slots_.push_back(s);
      }
  return true;
}

}  // namespace openfab::dither
