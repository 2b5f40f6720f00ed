#include "core/dither/material_channels.h"

#include <algorithm>
#include <limits>
#include <utility>

#include <tbb/parallel_for.h>

namespace openfab::dither {

bool MaterialChannels::addFrom(const engine::MixtureGrid& mixtures) {
  // Chunks of the grid find, in parallel, where each unseen slot first
  // appears (voxel, then place in its list); the new slots then take
  // channels in that order, the numbering a serial scan gives. A slab is
  // scanned twice per render (ditherer and quality report), and serially
  // it cost 4 % of a 12-inch print.
  constexpr std::size_t kChunk = std::size_t(1) << 18;
  constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
  using Firsts = std::array<std::uint64_t, engine::kMaxMaterialsPerWorld + 1>;
  const std::size_t n = mixtures.voxelCount();
  std::vector<Firsts> firsts((n + kChunk - 1) / kChunk);
  std::uint64_t seen = 0;  // bit s - 1 for slot s
  for (const engine::MaterialSlot s : slots_) seen |= engine::slotBit(s);
  // Every slot the grid may hold is known: nothing to scan for (after the
  // first slabs, nearly always; the scans were 3-5 % of the marble table).
  if ((mixtures.possibleSlots() & ~seen) == 0) return false;
  tbb::parallel_for(std::size_t(0), firsts.size(), [&](std::size_t k) {
    Firsts& first = firsts[k];
    first.fill(kNone);
    const std::size_t end = std::min(n, (k + 1) * kChunk);
    // Nearly always every slot of a chunk is known: a quick pass over its
    // solid voxels finds out, and only a chunk with a new slot is searched
    // in order.
    std::uint64_t present = 0;
    for (std::size_t v = mixtures.nextSolid(k * kChunk, end); v < end; v = mixtures.nextSolid(v + 1, end)) {
      const auto materials = mixtures.materials(v);
      for (const engine::MaterialSlot s : materials) present |= std::uint64_t(1) << ((s - 1) & 63);
    }
    // The search stops once each new slot of the chunk is placed: it
    // appears early in the chunk, as a rule, which the whole scan of the
    // first slab paid for twice (a tenth of a second of the 12-inch
    // amber's first slice).
    std::uint64_t wanted = present & ~seen;
    for (std::size_t v = mixtures.nextSolid(k * kChunk, end); wanted && v < end; v = mixtures.nextSolid(v + 1, end)) {
      const auto materials = mixtures.materials(v);
      for (std::size_t i = 0; i < materials.size(); ++i) {
        const engine::MaterialSlot s = materials[i];
        const std::uint64_t bit = std::uint64_t(1) << ((s - 1) & 63);
        if (!(wanted & bit)) continue;
        first[s] = std::uint64_t(v) * engine::kMaxMaterialsPerVoxel + i;
        wanted &= ~bit;
      }
    }
  });
  std::vector<std::pair<std::uint64_t, engine::MaterialSlot>> found;
  for (int s = 0; s <= engine::kMaxMaterialsPerWorld; ++s) {
    std::uint64_t at = kNone;
    for (const Firsts& first : firsts) at = std::min(at, first[s]);
    if (at != kNone) found.emplace_back(at, static_cast<engine::MaterialSlot>(s));
  }
  std::sort(found.begin(), found.end());
  for (const auto& [at, s] : found) {
    channel_[s] = count();
    slots_.push_back(s);
  }
  return !found.empty();
}

}  // namespace openfab::dither
