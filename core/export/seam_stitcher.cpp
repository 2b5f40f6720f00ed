#include "core/export/seam_stitcher.h"

namespace openfab::exporter {

SeamStitcher::Addition SeamStitcher::add(const MaterialSurfacePiece& piece, int bottomLayer, int topLayer) {
  Addition out;
  std::vector<std::uint32_t> global(piece.points.size());
  std::unordered_map<std::uint64_t, std::uint32_t> nextSeam;
  for (std::size_t i = 0; i < piece.points.size(); ++i) {
    const LatticePoint& p = piece.points[i];
    if (onLayer(p, bottomLayer)) {
      if (auto it = seam_.find(planeKey(p)); it != seam_.end()) {
        global[i] = it->second;
        continue;
      }
    }
    global[i] = pointCount_++;
    out.newPoints.push_back(p);
    if (onLayer(p, topLayer)) nextSeam.emplace(planeKey(p), global[i]);
  }
  out.triangles.reserve(piece.triangles.size());
  for (const auto& t : piece.triangles) out.triangles.push_back({global[t[0]], global[t[1]], global[t[2]]});
  seam_ = std::move(nextSeam);
  return out;
}

void SeamStitcher::restore(std::uint32_t pointCount,
                           const std::vector<std::pair<LatticePoint, std::uint32_t>>& seamPoints) {
  pointCount_ = pointCount;
  seam_.clear();
  for (const auto& [p, index] : seamPoints) seam_.emplace(planeKey(p), index);
}

}  // namespace openfab::exporter
