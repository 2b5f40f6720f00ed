#include "core/geometry/mesh_reader.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/geometry/mesh_check.h"

namespace openfab {
namespace {

const std::string kMeshes = std::string(OPENFAB_SAMPLES) + "/meshes/";

TEST(MeshReader, ClosedMeshesAreClosed) {
  for (const char* name : {"bunny-closed-6k.obj", "armadillo-closed-29k.obj", "fandisk.obj", "articulated-butterfly.stl"}) {
    SCOPED_TRACE(name);
    auto report = geometry::checkMesh(geometry::readMeshFile(kMeshes + name));
    EXPECT_TRUE(report.closed()) << report.summary();
  }
}

TEST(MeshReader, OpenMeshesReportBoundaryEdges) {
  auto bunny = geometry::checkMesh(geometry::readMeshFile(kMeshes + "stanford-bunny.obj"));
  EXPECT_GT(bunny.boundaryEdges, 0);
  auto suzanne = geometry::checkMesh(geometry::readMeshFile(kMeshes + "suzanne.obj"));
  EXPECT_GT(suzanne.boundaryEdges, 0);
}

TEST(MeshReader, ThreeMfBuildItemsAndBaseMaterials) {
  auto mesh = geometry::readMeshFile(kMeshes + "multiple_cylinders.3mf");
  EXPECT_GT(mesh.triangles.size(), 0u);
  ASSERT_FALSE(mesh.fileMaterials.empty());
  EXPECT_EQ(mesh.fileMaterials[0].name, "BaseMaterial");
  EXPECT_EQ(mesh.triangleMaterial.size(), mesh.triangles.size());
  for (auto m : mesh.triangleMaterial) EXPECT_GE(m, 0);
  auto box = geometry::readMeshFile(kMeshes + "box.3mf");
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_TRUE(geometry::checkMesh(box).closed());
}

TEST(MeshReader, MissingAndMalformedFilesAreInputErrors) {
  EXPECT_THROW(geometry::readMeshFile(kMeshes + "nope.obj"), InputError);
  EXPECT_THROW(geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/default.fab"), InputError);
}

}  // namespace
}  // namespace openfab
