#include "core/engine/mixture.h"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "core/common/memory.h"

namespace openfab::engine {

MixtureGrid::MixtureGrid(std::size_t voxelCount, int capacity)
    : capacity_(capacity), count_(voxelCount, 0), slots_(voxelCount * capacity), units_(voxelCount * stored()) {
  assert(capacity >= 1 && capacity <= kMaxMaterialsPerVoxel);
}

void MixtureGrid::resize(std::size_t voxelCount) {
  count_.resize(voxelCount, 0);
  slots_.resize(voxelCount * capacity_);
  units_.resize(voxelCount * stored());
}

void MixtureGrid::clear(std::size_t begin, std::size_t end) { std::fill(count_.begin() + begin, count_.begin() + end, 0); }

void MixtureGrid::releaseFrom(std::size_t first) {
  const auto release = [first](auto& v, std::size_t perVoxel) {
    if (first * perVoxel < v.capacity())
      releasePages(v.data() + first * perVoxel, (v.capacity() - first * perVoxel) * sizeof(v[0]));
  };
  release(count_, 1);
  release(slots_, std::size_t(capacity_));
  release(units_, stored());
}

void MixtureGrid::set(std::size_t v, std::span<const MaterialSlot> materials, std::span<const float> quantities) {
  MaterialSlot* slots = slots_.data() + v * capacity_;
  // A local: the byte stores into `slots` could alias the member.
  const int capacity = capacity_;
  float q[kMaxMaterialsPerVoxel];
  int n = 0, largest = 0;
  float total = 0, most = 0;
  for (std::size_t i = 0; i < materials.size() && n < capacity; ++i) {
    if (!(quantities[i] > 0) || materials[i] == 0) continue;
    slots[n] = materials[i];
    q[n] = quantities[i];
    total += quantities[i];
    // The largest so far in a register: re-read from q just after its
    // store, it stalled on store forwarding.
    largest = q[n] > most ? n : largest;
    most = q[n] > most ? q[n] : most;
    ++n;
  }
  // Every share but the largest, in list order, takes its nearest unit
  // within what is left; the largest takes the rest. The last share is
  // what the others leave, so it is not stored.
  std::uint16_t* stored = units_.data() + v * this->stored();
  count_[v] = static_cast<std::uint8_t>(n);
  if (n < 2) return;  // one material: the whole voxel, nothing stored
  if (n == 2) {
    stored[0] = firstOfTwo(q[0], q[1]);  // what the loop below gives for n = 2
    return;
  }
  std::uint32_t left = Shares::kUnits;
  for (int i = 0; i < n; ++i) {
    if (i == largest) continue;
    const std::uint32_t u = std::min(roundedUnits(q[i] / total), left);
    left -= u;
    if (i + 1 < n) stored[i] = static_cast<std::uint16_t>(u);
  }
  if (largest + 1 < n) stored[largest] = static_cast<std::uint16_t>(left);
}

std::size_t MixtureGrid::skipVoid(std::size_t v, std::size_t end) const {
  const std::uint8_t* count = count_.data();
  for (; v < end && v % 8 != 0; ++v)
    if (count[v]) return v;
  // 32 voxels a step while all are void (rows between the small parts of
  // a layer are long runs of it), then 8.
  for (; v + 32 <= end; v += 32) {
    std::uint64_t word[4];
    std::memcpy(word, count + v, sizeof word);
    if (word[0] | word[1] | word[2] | word[3]) break;
  }
  for (; v + 8 <= end; v += 8) {
    std::uint64_t word;
    std::memcpy(&word, count + v, sizeof word);
    if (word) break;
  }
  for (; v < end; ++v)
    if (count[v]) return v;
  return end;
}

void MixtureGrid::copy(std::size_t to, const MixtureGrid& from, std::size_t v, std::size_t voxels) {
  if (from.capacity_ == capacity_) {
    // The same layout: the run's three arrays at once (entries past a
    // voxel's count come along, unread). Per voxel this was 4.5 % of the
    // Studio's edit to slice.
    std::copy_n(from.count_.data() + v, voxels, count_.data() + to);
    std::copy_n(from.slots_.data() + v * capacity_, voxels * capacity_, slots_.data() + to * capacity_);
    std::copy_n(from.units_.data() + v * stored(), voxels * stored(), units_.data() + to * stored());
    return;
  }
  for (std::size_t k = 0; k < voxels; ++k, ++to, ++v) {
    const int n = std::min<int>(from.count_[v], capacity_);
    // A plain loop: for a handful of entries a memmove call costs more.
    const MaterialSlot* fromSlots = from.slots_.data() + v * from.capacity_;
    const std::uint16_t* fromUnits = from.units_.data() + v * from.stored();
    MaterialSlot* toSlots = slots_.data() + to * capacity_;
    std::uint16_t* toUnits = units_.data() + to * stored();
    for (int i = 0; i < n; ++i) toSlots[i] = fromSlots[i];
    for (int i = 0; i + 1 < n; ++i) toUnits[i] = fromUnits[i];
    count_[to] = static_cast<std::uint8_t>(n);
  }
}

void MixtureGrid::setSingle(std::size_t v, MaterialSlot material) {
  slots_[v * capacity_] = material;
  count_[v] = material ? 1 : 0;
}

}  // namespace openfab::engine

namespace openfab::engine {

void MixtureGrid::fillSingle(std::size_t begin, std::size_t end, MaterialSlot material) {
  if (capacity_ == 1) {
    // Dense runs: two straight fills the compiler turns into memsets.
    std::fill(slots_.begin() + begin, slots_.begin() + end, material);
    std::fill(count_.begin() + begin, count_.begin() + end, material ? 1 : 0);
    return;
  }
  for (std::size_t v = begin; v < end; ++v) setSingle(v, material);
}

}  // namespace openfab::engine
