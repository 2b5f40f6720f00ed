#include "core/geometry/mesh_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/common/error.h"

namespace openfab::geometry {

TriangleMesh readMeshFile(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string(), "mesh file not found");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  TriangleMesh mesh;
  if (ext == ".3mf") {
    mesh = readWith3mf(path);
  } else if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl") {
    mesh = readWithOpenMesh(path);
  } else {
    throw InputError(path.string(), "unsupported mesh format '" + ext +
                                        "' (expected .obj, .ply, .off, .stl or .3mf)");
  }
  if (mesh.triangles.empty()) throw InputError(path.string(), "mesh has no triangles");
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(path.string(), "mesh has a vertex with a non-finite coordinate");
  return mesh;
}

}  // namespace openfab::geometry
