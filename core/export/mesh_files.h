#pragma once
// The mesh files of the thesis's route to printers that only take meshes
// (the Connex 500 driver takes one mesh per material): one binary STL per
// material, written with OpenMesh, and one 3MF holding every material's
// mesh as an object with its base material, written with lib3mf.
#include <filesystem>
#include <string>
#include <vector>

#include "core/export/mesh_spool.h"
#include "core/world/printer.h"

namespace openfab::exporter {

// Maps lattice points to millimetres in the printer's build volume.
struct LatticeFrame {
  double voxelMm[3] = {1, 1, 1};
  double originMm[3] = {0, 0, 0};  // position of voxel (0,0,0)'s corner
  double coordinate(int axis, std::int32_t lattice) const {
    return originMm[axis] + (lattice * 0.5 + 0.5) * voxelMm[axis];
  }
};

struct MaterialMesh {
  world::Material material;
  const MeshSpool* spool = nullptr;
};

// A spooled mesh in memory, in millimetres, with its vertices numbered in
// order of first use by the triangles. The stitcher numbers vertices in the
// order slabs deliver them, which depends on the slab height; triangle
// order does not, so this numbering makes the files independent of the
// memory budget.
struct MillimetreMesh {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};
MillimetreMesh loadMesh(const MeshSpool& spool, const LatticeFrame& frame);

// Both throw InputError naming the file if it cannot be written or would
// exceed the format's limits; a failed write leaves no file behind.
void writeBinaryStl(const std::filesystem::path& path, const MaterialMesh& mesh, const LatticeFrame& frame);
void writeThreeMf(const std::filesystem::path& path, const std::vector<MaterialMesh>& meshes,
                  const LatticeFrame& frame);

}  // namespace openfab::exporter
