#pragma once
// Material mixtures of one slab, as the volume phase produces them and the
// dither stage consumes them (thesis §4.5, §6.1: at most 16 materials per
// voxel out of 64 in the world).
//
// Materials are named by their palette slot: 1..64 in the order of the
// printer's material list; slot 0 is void. Storage is dense with a fixed
// capacity K per voxel, where K is the largest number of materials any
// object in the slab can produce (1 for constant materials), so memory is
// exactly nx*ny*nz*(1 + K + 2(K - 1)) bytes and known before the slab is
// allocated.
//
// Shares are kept as 16-bit counts of 1/32768 of the voxel that sum to
// exactly 32768, not as floats: the slab is the engine's largest buffer (a
// 12-inch layer holds 13 M voxels), and a step of 2^-15 is far below what
// any dither resolves. A power of two keeps halves, quarters and the other
// dyadic shares exact, as floats had them, so a 50/50 mixture stays one.
// Since they sum to exactly 32768, a voxel's last share is not stored but
// is what the others leave: two materials cost 5 bytes a voxel, not 7, and
// one costs 2, not 4 (a 12-inch layer of two materials, 26 MB less).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/common/uninitialized_allocator.h"

namespace openfab::engine {

inline constexpr int kMaxMaterialsPerVoxel = 16;
inline constexpr int kMaxMaterialsPerWorld = 64;
using MaterialSlot = std::uint8_t;  // 0 = void, 1..64 = printer material
// A slot's bit in a mask of slots: bit s - 1 for slot s, none for void.
constexpr std::uint64_t slotBit(MaterialSlot s) { return s ? std::uint64_t(1) << ((s - 1) & 63) : 0; }

// A voxel's shares, read as floats in [0, 1].
class Shares {
 public:
  static constexpr std::uint32_t kUnits = 32768;  // the whole voxel

  // `stored` holds the first n - 1 shares; the last is what they leave.
  Shares(const std::uint16_t* stored, std::size_t n) : stored_(stored), n_(n), last_(kUnits) {
    for (std::size_t i = 0; i + 1 < n; ++i) last_ -= stored[i];
  }
  std::size_t size() const { return n_; }
  float operator[](std::size_t i) const { return float(units(i)) * (1.0f / float(kUnits)); }
  // The share in whole 1/kUnits, for exact integer sums.
  std::uint32_t units(std::size_t i) const { return i + 1 < n_ ? stored_[i] : last_; }

 private:
  const std::uint16_t* stored_;
  std::size_t n_;
  std::uint32_t last_;
};

class MixtureGrid {
 public:
  MixtureGrid() = default;
  MixtureGrid(std::size_t voxelCount, int capacity);

  std::size_t voxelCount() const { return count_.size(); }
  int capacity() const { return capacity_; }
  // What the grid's writer promises: no voxel holds a slot outside this
  // mask (bit s - 1 for slot s; every slot by default). Readers that look
  // for slots they have not seen yet (MaterialChannels::addFrom) need not
  // scan the grid once they know every slot it may hold.
  std::uint64_t possibleSlots() const { return possibleSlots_; }
  void setPossibleSlots(std::uint64_t mask) { possibleSlots_ = mask; }
  static std::size_t bytesPerVoxel(int capacity) {
    return 1 + std::size_t(capacity) * sizeof(MaterialSlot) + std::size_t(capacity - 1) * sizeof(std::uint16_t);
  }

  // Changes the number of voxels; shrinking keeps the allocation, so a
  // grid made for the tallest slab serves shorter ones without reallocating.
  void resize(std::size_t voxelCount);
  // Clears voxels [begin, end) to void.
  void clear(std::size_t begin, std::size_t end);
  // Gives back the memory of voxels from `first` on, to the end of what is
  // allocated (a slab cut short, engine/render.cpp); they read as void
  // until set again.
  void releaseFrom(std::size_t first);
  // Number of (material, quantity) entries stored for voxel v.
  int size(std::size_t v) const { return count_[v]; }
  // Every voxel's size(), for scans that read a row of them at once.
  const std::uint8_t* sizes() const { return count_.data(); }
  // The first voxel in [v, end) that is not void, or end. Skips void a
  // word at a time: scans over a print's empty space cost next to nothing.
  // Inline for the common answer, v itself: scans over dense parts ask
  // once per voxel.
  std::size_t nextSolid(std::size_t v, std::size_t end) const {
    return v < end && count_[v] ? v : skipVoid(v, end);
  }
  // Whether voxel v holds exactly these materials, in this order: scans
  // over runs of the same mixture (support, a constant material, a
  // grading of two) test this and sum the run at once.
  bool holdsOnly(std::size_t v, MaterialSlot material) const {
    return count_[v] == 1 && slots_[v * capacity_] == material;
  }
  bool holdsOnly(std::size_t v, MaterialSlot first, MaterialSlot second) const {
    return count_[v] == 2 && slots_[v * capacity_] == first && slots_[v * capacity_ + 1] == second;
  }
  std::span<const MaterialSlot> materials(std::size_t v) const {
    return {slots_.data() + v * capacity_, count_[v]};
  }
  Shares quantities(std::size_t v) const { return {units_.data() + v * stored(), count_[v]}; }
  // Replaces voxel v's mixture. Entries with quantity <= 0 are dropped, and
  // the rest are normalised to sum to 1 (the voxel is completely filled):
  // each share but the largest is rounded to the nearest 32768th, and the
  // largest takes the rest, so the shares sum to exactly 1. An empty result
  // leaves the voxel void.
  void set(std::size_t v, std::span<const MaterialSlot> materials, std::span<const float> quantities);
  // set() of a list of two entries (a two-material grading, the usual
  // fablet), as straight-line code inlined into the caller's loop: out of
  // line, with the general loop, it was a tenth of the marble table.
  void setTwo(std::size_t v, MaterialSlot a, float qa, MaterialSlot b, float qb) {
    const bool hasA = qa > 0 && a != 0, hasB = qb > 0 && b != 0;
    MaterialSlot* slots = slots_.data() + v * capacity_;
    if (!(hasA && hasB) || capacity_ < 2) {
      // At most one entry kept (the first, if the grid holds only one).
      count_[v] = hasA || hasB;
      slots[0] = hasA ? a : b;
      return;
    }
    slots[0] = a;
    slots[1] = b;
    count_[v] = 2;
    units_[v * stored()] = firstOfTwo(qa, qb);
  }
  // Voxels [v, v + voxels) of `from` as they are (already filtered and
  // normalised), into [to, to + voxels); `from` may have a larger
  // capacity if the voxels fit.
  void copy(std::size_t to, const MixtureGrid& from, std::size_t v, std::size_t voxels = 1);
  // Single-material shortcuts: one voxel, or the run [begin, end).
  void setSingle(std::size_t v, MaterialSlot material);
  void fillSingle(std::size_t begin, std::size_t end, MaterialSlot material);

 private:
  // nextSolid's scan past void.
  std::size_t skipVoid(std::size_t v, std::size_t end) const;
  // Shares stored per voxel: all but the last.
  std::size_t stored() const { return std::size_t(capacity_ - 1); }
  static std::uint32_t roundedUnits(float share);
  // The stored units of the first of two kept entries: the smaller share
  // (the first on a tie) is rounded and the larger takes the rest, with
  // one division and no branch on which is larger (either may be, and that
  // branch mispredicted about every other voxel).
  static std::uint16_t firstOfTwo(float qa, float qb) {
    const bool firstLarger = !(qb > qa);
    const std::uint32_t u = std::min(roundedUnits((firstLarger ? qb : qa) / (qa + qb)), Shares::kUnits);
    return static_cast<std::uint16_t>(firstLarger ? Shares::kUnits - u : u);
  }

  int capacity_ = 0;
  std::uint64_t possibleSlots_ = ~std::uint64_t(0);
  std::vector<std::uint8_t> count_;
  // Entries beyond a voxel's count are never read, so they are left
  // uninitialized: a grid for a whole slice costs no fill, and only the
  // pages of voxels that are set are ever touched.
  std::vector<MaterialSlot, UninitializedAllocator<MaterialSlot>> slots_;
  std::vector<std::uint16_t, UninitializedAllocator<std::uint16_t>> units_;  // stored() per voxel, 1/Shares::kUnits each
};

// A share in [0, 1] to its nearest whole unit; an infinite total makes
// the share NaN, which takes nothing (max() takes it to 0).
inline std::uint32_t MixtureGrid::roundedUnits(float share) {
  const float clamped = std::min(std::max(0.0f, share), 1.0f);
  return static_cast<std::uint32_t>(clamped * float(Shares::kUnits) + 0.5f);
}

}  // namespace openfab::engine
