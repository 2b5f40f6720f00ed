// Binary STL through OpenMesh.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <fstream>
#include <stdexcept>

#include "core/common/error.h"
#include "core/export/export_limits.h"
#include "core/export/mesh_files.h"
#include "core/export/staged_file.h"

namespace openfab::exporter {

void writeBinaryStl(const std::filesystem::path& path, const MaterialMesh& mesh, const LatticeFrame& frame) {
  if (std::int64_t(mesh.spool->triangleCount()) > kMaxStlTriangles)
    throw InputError(path.string(), "too many triangles for binary STL");
  const MillimetreMesh loaded = loadMesh(*mesh.spool, frame);
  OpenMesh::TriMesh_ArrayKernelT<> om;
  om.reserve(loaded.positions.size(), 3 * loaded.triangles.size() / 2, loaded.triangles.size());
  for (const auto& p : loaded.positions) om.add_vertex({p[0], p[1], p[2]});
  std::uint64_t rejected = 0;
  for (const auto& t : loaded.triangles)
    if (!om.add_face(om.vertex_handle(t[0]), om.vertex_handle(t[1]), om.vertex_handle(t[2])).is_valid())
      ++rejected;
  // Flying edges on a label map yields a closed 2-manifold; OpenMesh
  // refusing a face would mean our stitching is broken, not the input.
  if (rejected > 0)
    throw std::logic_error("material '" + mesh.material.name + "': " + std::to_string(rejected) +
                           " non-manifold triangles after stitching");

  StagedFile staged(path);
  bool written = false;
  {
    // The stream form: OpenMesh picks the writer by extension, and the
    // temporary's name does not end in .stl.
    std::ofstream out(staged.tempPath(), std::ios::binary);
    omlog().disable();  // OpenMesh logs every write on stdout
    written = out && OpenMesh::IO::write_mesh(om, out, ".stl", OpenMesh::IO::Options::Binary);
    omlog().enable();
    out.flush();
    written = written && out.good();
  }
  // OpenMesh does not always report short writes (full disk): check the
  // size a binary STL must have.
  std::error_code ec;
  const auto size = std::filesystem::file_size(staged.tempPath(), ec);
  if (!written || ec || size != 84 + 50 * std::uintmax_t(om.n_faces()))
    throw InputError(path.string(), "cannot write STL file (disk full or not writable)");
  staged.commit();
}

}  // namespace openfab::exporter
