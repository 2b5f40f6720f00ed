#pragma once
// The displaced micro vertices of the patches displaced last, kept so the
// surface phase runs once for a patch that several streams displace: the
// voxelizer's band and the nearest-surface cache each displace every patch
// they reach, and the cache again after it evicted one. At 6 inches the
// Spikes on the armadillo displaced 99.8 M micro vertices, of which 30.7 M
// were distinct, most of the repeats within a few layers of each other.
//
// A patch's micro vertices follow from the patch alone (its tessellation
// and the surface phase are functions of it), so what the memo returns is
// bit for bit what displacing the patch again would give.
#include <array>
#include <cstdint>
#include <list>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tessellate/patches.h"

namespace openfab::tessellate {

class DisplacementMemo {
 public:
  explicit DisplacementMemo(std::size_t capBytes) : capBytes_(capBytes) {}

  struct Displaced {
    std::vector<glm::dvec3> positions;  // the patch's micro vertices, displaced (mm)
    std::int64_t clamped = 0;           // displacements held to the bound
  };

  // The patch's displaced micro vertices if held, now the most recently
  // used; null otherwise.
  const Displaced* find(const Patch& patch);
  // Holds a patch's displaced micro vertices, dropping the least recently
  // used patches beyond the cap.
  void keep(const Patch& patch, std::span<const glm::dvec3> positions, std::int64_t clamped);

  std::size_t bytes() const;
  std::size_t patchesHeld() const { return recent_.size(); }

 private:
  // A patch is its base triangle and its corners' weights, bit for bit.
  struct Key {
    std::uint32_t triangle;
    std::array<std::uint64_t, 9> weights;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Entry {
    Key key;
    Displaced displaced;
  };
  static Key keyOf(const Patch& patch);
  static std::size_t entryBytes(const Entry& e);

  std::size_t capBytes_;
  std::size_t heldBytes_ = 0;
  std::list<Entry> recent_;  // most recently used first
  std::unordered_map<Key, std::list<Entry>::iterator, KeyHash> index_;
};

}  // namespace openfab::tessellate
