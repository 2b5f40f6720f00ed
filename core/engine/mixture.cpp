#include "core/engine/mixture.h"

#include <algorithm>
#include <cassert>

namespace openfab::engine {

MixtureGrid::MixtureGrid(std::size_t voxelCount, int capacity)
    : capacity_(capacity), count_(voxelCount, 0), slots_(voxelCount * capacity), quantities_(voxelCount * capacity) {
  assert(capacity >= 1 && capacity <= kMaxMaterialsPerVoxel);
}

void MixtureGrid::resize(std::size_t voxelCount) {
  count_.resize(voxelCount, 0);
  slots_.resize(voxelCount * capacity_);
  quantities_.resize(voxelCount * capacity_);
}

void MixtureGrid::clear(std::size_t begin, std::size_t end) { std::fill(count_.begin() + begin, count_.begin() + end, 0); }

void MixtureGrid::set(std::size_t v, std::span<const MaterialSlot> materials, std::span<const float> quantities) {
  MaterialSlot* slots = slots_.data() + v * capacity_;
  float* q = quantities_.data() + v * capacity_;
  int n = 0;
  float total = 0;
  for (std::size_t i = 0; i < materials.size() && n < capacity_; ++i) {
    if (!(quantities[i] > 0) || materials[i] == 0) continue;
    slots[n] = materials[i];
    q[n] = quantities[i];
    total += quantities[i];
    ++n;
  }
  for (int i = 0; i < n; ++i) q[i] /= total;
  count_[v] = static_cast<std::uint8_t>(n);
}

void MixtureGrid::copy(std::size_t to, const MixtureGrid& from, std::size_t v) {
  const int n = std::min<int>(from.count_[v], capacity_);
  // A plain loop: for a handful of entries a memmove call costs more.
  const MaterialSlot* fromSlots = from.slots_.data() + v * from.capacity_;
  const float* fromQuantities = from.quantities_.data() + v * from.capacity_;
  MaterialSlot* toSlots = slots_.data() + to * capacity_;
  float* toQuantities = quantities_.data() + to * capacity_;
  for (int i = 0; i < n; ++i) toSlots[i] = fromSlots[i], toQuantities[i] = fromQuantities[i];
  count_[to] = static_cast<std::uint8_t>(n);
}

void MixtureGrid::setSingle(std::size_t v, MaterialSlot material) {
  slots_[v * capacity_] = material;
  quantities_[v * capacity_] = 1.0f;
  count_[v] = material ? 1 : 0;
}

}  // namespace openfab::engine

namespace openfab::engine {

void MixtureGrid::fillSingle(std::size_t begin, std::size_t end, MaterialSlot material) {
  if (capacity_ == 1) {
    // Dense runs: three straight fills the compiler turns into memset-like loops.
    std::fill(slots_.begin() + begin, slots_.begin() + end, material);
    std::fill(quantities_.begin() + begin, quantities_.begin() + end, 1.0f);
    std::fill(count_.begin() + begin, count_.begin() + end, material ? 1 : 0);
    return;
  }
  for (std::size_t v = begin; v < end; ++v) setSingle(v, material);
}

}  // namespace openfab::engine
