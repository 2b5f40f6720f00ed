#pragma once
// Reads a mesh file into a TriangleMesh: OBJ, PLY, OFF and STL through
// OpenMesh, 3MF through lib3mf (with its build items, component transforms
// and base materials). Throws InputError naming the file on failure.
#include <filesystem>

#include "core/geometry/triangle_mesh.h"

namespace openfab::geometry {

TriangleMesh readMeshFile(const std::filesystem::path& path);

// The two readers behind readMeshFile, one per library.
TriangleMesh readWithOpenMesh(const std::filesystem::path& path);
TriangleMesh readWith3mf(const std::filesystem::path& path);

}  // namespace openfab::geometry
