// OBJ, PLY, OFF and STL through OpenMesh. OpenMesh's importer keeps faces
// that would make an edge non-manifold by duplicating their vertices, so no
// geometry is lost; checkMesh() judges topology on welded positions.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"

namespace openfab::geometry {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

TriangleMesh readWithOpenMesh(const std::filesystem::path& path) {
  PolyMesh poly;
  // OpenMesh reports complex edges on its own error stream; we report
  // topology ourselves, so silence it while reading.
  omerr().disable();
  omlog().disable();
  const bool ok = OpenMesh::IO::read_mesh(poly, path.string());
  omerr().enable();
  omlog().enable();
  if (!ok) throw InputError(path.string(), "cannot read mesh (malformed or unsupported file)");

  TriangleMesh mesh;
  mesh.positions.reserve(poly.n_vertices());
  for (auto v : poly.vertices()) {
    const auto& p = poly.point(v);
    mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  mesh.triangles.reserve(poly.n_faces());
  for (auto f : poly.faces()) {
    std::vector<std::uint32_t> ring;
    for (auto v : poly.fv_range(f)) ring.push_back(static_cast<std::uint32_t>(v.idx()));
    // Fan triangulation: faces from mesh files are planar and convex in
    // practice (quads of CAD exports); a fan keeps the shared edges intact.
    for (std::size_t i = 1; i + 1 < ring.size(); ++i)
      mesh.triangles.push_back({ring[0], ring[i], ring[i + 1]});
  }
  return mesh;
}

}  // namespace openfab::geometry
