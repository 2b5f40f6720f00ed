// OBJ, PLY, OFF and STL through OpenMesh. OpenMesh's importer keeps faces
// that would make an edge non-manifold by duplicating their vertices, so no
// geometry is lost; checkMesh() judges topology on welded positions.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <bit>
#include <cctype>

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
  // Texture coordinates are per halfedge (OBJ "f v/vt": seams keep both
  // sides) or per vertex (PLY); request both and take what the file has.
  poly.request_halfedge_texcoords2D();
  poly.request_vertex_texcoords2D();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::FaceTexCoord | OpenMesh::IO::Options::VertexTexCoord;
  const bool ok = OpenMesh::IO::read_mesh(poly, path.string(), options);
  omerr().enable();
  omlog().enable();
  if (!ok) throw InputError(path.string(), "cannot read mesh (malformed or unsupported file)");

  TriangleMesh mesh;
  mesh.positions.reserve(poly.n_vertices());
  for (auto v : poly.vertices()) {
    const auto& p = poly.point(v);
    mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  // STL has no texture coordinates, whatever the options say afterwards
  // (OpenMesh leaves the requested flags set and the values unfilled).
  std::string ext = path.extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const bool canHaveUv = ext != ".stl";
  const bool faceUv = canHaveUv && options.face_has_texcoord();
  const bool vertexUv = canHaveUv && !faceUv && options.vertex_has_texcoord();
  CornerAttribute uv{"uv", 2, false, {}};
  mesh.triangles.reserve(poly.n_faces());
  for (auto f : poly.faces()) {
    std::vector<std::uint32_t> ring;
    std::vector<OpenMesh::Vec2f> ringUv;
    for (auto h : poly.fh_range(f)) {
      const auto v = poly.to_vertex_handle(h);
      ring.push_back(static_cast<std::uint32_t>(v.idx()));
      if (faceUv) ringUv.push_back(poly.texcoord2D(h));
      else if (vertexUv) ringUv.push_back(poly.texcoord2D(v));
    }
    // Fan triangulation: faces from mesh files are planar and convex in
    // practice (quads of CAD exports); a fan keeps the shared edges intact.
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
      mesh.triangles.push_back({ring[0], ring[i], ring[i + 1]});
      if (ringUv.empty()) continue;
      for (std::size_t c : {std::size_t(0), i, i + 1})
        for (int k = 0; k < 2; ++k) uv.words.push_back(std::bit_cast<std::uint32_t>(ringUv[c][k]));
    }
  }
  if (!uv.words.empty()) mesh.attributes.push_back(std::move(uv));
  return mesh;
}

}  // namespace openfab::geometry
