#include "core/tessellate/displacement_memo.h"

#include <bit>

namespace openfab::tessellate {

DisplacementMemo::Key DisplacementMemo::keyOf(const Patch& patch) {
  Key k{patch.triangle, {}};
  for (int c = 0; c < 3; ++c)
    for (int a = 0; a < 3; ++a) k.weights[3 * c + a] = std::bit_cast<std::uint64_t>(patch.corners[c].weights[a]);
  return k;
}

std::size_t DisplacementMemo::KeyHash::operator()(const Key& k) const {
  // FNV-1a over the words.
  std::uint64_t h = 14695981039346656037ull ^ k.triangle;
  for (std::uint64_t w : k.weights) h = (h ^ w) * 1099511628211ull;
  return static_cast<std::size_t>(h ^ (h >> 32));
}

std::size_t DisplacementMemo::entryBytes(const Entry& e) {
  // The list node and the index's node and bucket, roughly.
  constexpr std::size_t kNodes = 2 * sizeof(void*) + sizeof(Key) + 3 * sizeof(void*);
  return sizeof(Entry) + kNodes + e.displaced.positions.capacity() * sizeof(glm::dvec3);
}

const DisplacementMemo::Displaced* DisplacementMemo::find(const Patch& patch) {
  const auto at = index_.find(keyOf(patch));
  if (at == index_.end()) return nullptr;
  recent_.splice(recent_.begin(), recent_, at->second);
  return &at->second->displaced;
}

void DisplacementMemo::keep(const Patch& patch, std::span<const glm::dvec3> positions, std::int64_t clamped) {
  const Key key = keyOf(patch);
  if (const auto at = index_.find(key); at != index_.end()) {
    heldBytes_ -= entryBytes(*at->second);
    recent_.erase(at->second);
    index_.erase(at);
  }
  recent_.push_front({key, {std::vector<glm::dvec3>(positions.begin(), positions.end()), clamped}});
  index_.emplace(key, recent_.begin());
  heldBytes_ += entryBytes(recent_.front());
  while (heldBytes_ > capBytes_ && !recent_.empty()) {
    heldBytes_ -= entryBytes(recent_.back());
    index_.erase(recent_.back().key);
    recent_.pop_back();
  }
}

std::size_t DisplacementMemo::bytes() const { return heldBytes_ + index_.bucket_count() * sizeof(void*); }

}  // namespace openfab::tessellate
