#include <limits>

#include "core/export/mesh_files.h"

namespace openfab::exporter {

MillimetreMesh loadMesh(const MeshSpool& spool, const LatticeFrame& frame) {
  std::vector<LatticePoint> lattice;
  lattice.reserve(spool.pointCount());
  spool.forEachPoint([&](std::span<const LatticePoint> points) { lattice.insert(lattice.end(), points.begin(), points.end()); });

  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> renumber(lattice.size(), kUnused);
  MillimetreMesh mesh;
  mesh.positions.reserve(lattice.size());
  mesh.triangles.reserve(spool.triangleCount());
  spool.forEachTriangle([&](std::span<const std::array<std::uint32_t, 3>> triangles) {
    for (const auto& t : triangles) {
      std::array<std::uint32_t, 3> out;
      for (int k = 0; k < 3; ++k) {
        std::uint32_t& index = renumber[t[k]];
        if (index == kUnused) {
          index = std::uint32_t(mesh.positions.size());
          const LatticePoint& p = lattice[t[k]];
          mesh.positions.push_back({float(frame.coordinate(0, p[0])), float(frame.coordinate(1, p[1])),
                                    float(frame.coordinate(2, p[2]))});
        }
        out[k] = index;
      }
      mesh.triangles.push_back(out);
    }
  });
  return mesh;
}

}  // namespace openfab::exporter
