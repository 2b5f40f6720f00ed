#include "core/tessellate/patch_path.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <stdexcept>

namespace openfab::tessellate {

PatchPath PatchPath::child(int piece) const {
  // splitOnce throws past 60 levels, so no path runs out of its 128 bits.
  assert(depth < 64 && piece >= 0 && piece < 4);
  PatchPath c = *this;
  c.pieces[depth / 32] |= std::uint64_t(piece) << (2 * (depth % 32));
  c.depth = static_cast<std::uint8_t>(depth + 1);
  return c;
}

const Patch& PatchMaker::make(const PatchPath& path) {
  // Levels shared with the last patch's path are in the chain already.
  int shared = 0;
  if (!chain_.empty() && last_.triangle == path.triangle) {
    const int most = std::min(path.depth, last_.depth);
    shared = most;
    for (int w = 0; w < 2; ++w) {
      const std::uint64_t differ = path.pieces[w] ^ last_.pieces[w];
      if (differ) {
        shared = std::min(shared, 32 * w + std::countr_zero(differ) / 2);
        break;
      }
    }
  } else {
    chain_.assign(1, wholeTriangle(path.triangle));
  }
  chain_.resize(std::size_t(path.depth) + 1);
  Pieces pieces;
  for (int level = shared; level < path.depth; ++level) {
    const int count = splitOnce(frames_, chain_[level], maxEdge_, level, pieces);
    const int piece = path.pieceAt(level);
    if (piece >= count) {
      chain_.clear();  // its levels from `shared` down are no longer last_'s
      throw std::logic_error("tessellation: a patch path names a piece its patch does not split into");
    }
    chain_[level + 1] = pieces[piece];
  }
  last_ = path;
  return chain_[path.depth];
}

}  // namespace openfab::tessellate
