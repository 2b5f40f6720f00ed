#pragma once
// A patch named by how it was cut from its base triangle: which of
// splitOnce's pieces was taken at each level, 2 bits a level. A queue that
// holds many patches for later (DisplacedSurface's waiting pieces: a
// quarter of a million through the 12-inch insect in amber's wings) holds
// them as paths, 24 bytes, not the 128 of a Patch, and makes each again
// when it needs it. A patch's pieces depend only on the patch, so the
// patch made again is the same, bit for bit.
#include <array>
#include <cstdint>
#include <vector>

#include "core/tessellate/patches.h"

namespace openfab::tessellate {

struct PatchPath {
  // Piece taken at level i in bits 2i and 2i + 1 of the 128 (splitOnce
  // stops short of 64 levels).
  std::array<std::uint64_t, 2> pieces{};
  std::uint32_t triangle = 0;
  std::uint8_t depth = 0;  // splits from the whole triangle

  static PatchPath whole(std::uint32_t t) { return {{}, t, 0}; }
  // The path of piece `piece` (0..3) of this patch.
  PatchPath child(int piece) const;
  int pieceAt(int level) const { return int(pieces[level / 32] >> (2 * (level % 32))) & 3; }
};

// Makes patches from their paths. It keeps the ancestors of the last patch
// it made, so the next costs only the splits below where their paths part:
// one for a sibling or a child, rather than one per level.
class PatchMaker {
 public:
  PatchMaker(const SurfaceFrames& frames, double maxEdge) : frames_(frames), maxEdge_(maxEdge) {}
  // Throws std::logic_error if the path names a piece that splitting does
  // not make (a path from another mesh or edge length).
  const Patch& make(const PatchPath& path);

 private:
  const SurfaceFrames& frames_;
  double maxEdge_;
  PatchPath last_;
  std::vector<Patch> chain_;  // chain_[d]: the ancestor of last_ at depth d; empty before the first
};

}  // namespace openfab::tessellate
