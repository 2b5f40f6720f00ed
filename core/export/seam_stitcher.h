#pragma once
// Joins the surface pieces of consecutive slabs into one indexed mesh per
// material. A piece's vertices on its bottom plane were already emitted by
// the previous piece (on that piece's top plane); they are matched by their
// exact lattice position, so the seam closes without any tolerance. Only the
// top plane's vertices are remembered: memory is bounded by one slice.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/export/slab_contour.h"

namespace openfab::exporter {

class SeamStitcher {
 public:
  // What a piece adds to the global mesh.
  struct Addition {
    std::vector<LatticePoint> newPoints;  // appended to the mesh in order
    std::vector<std::array<std::uint32_t, 3>> triangles;  // global indices
  };

  // `bottomLayer` / `topLayer`: global layers of the piece's first and last
  // slot layer.
  Addition add(const MaterialSurfacePiece& piece, int bottomLayer, int topLayer);

  // Restores the state after a resumed run: the mesh had `pointCount`
  // points, and `seamPoints` (with their global indices) lie on layer
  // `topLayer`, the top of the last piece.
  void restore(std::uint32_t pointCount, const std::vector<std::pair<LatticePoint, std::uint32_t>>& seamPoints);

  // True if a point lies on the plane of `layer` (lattice z = 2 * layer).
  static bool onLayer(const LatticePoint& p, int layer) { return p[2] == 2 * layer; }

 private:
  static std::uint64_t planeKey(const LatticePoint& p) {
    return (std::uint64_t(std::uint32_t(p[1])) << 32) | std::uint32_t(p[0]);
  }
  std::unordered_map<std::uint64_t, std::uint32_t> seam_;
  std::uint32_t pointCount_ = 0;
};

}  // namespace openfab::exporter
