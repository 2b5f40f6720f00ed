// Voxel volume against analytic and mesh volumes (parity voxelization).
#include <gtest/gtest.h>

#include "core/geometry/mesh_reader.h"
#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

using testing::MemorySink;

double renderedVolume(const world::FabWorld& w, int slot = 1) {
  MemorySink sink;
  engine::render(w, {}, sink);
  return sink.count(slot) * testing::voxelVolumeMm3(w.printer);
}

TEST(VoxelVolume, CubeMatchesItsVolume) {
  auto w = testing::emptyWorld(600, 0.02, {50, 50, 50});
  // An off-lattice cube so that no face lies on voxel centres.
  testing::addObject(w, "cube", testing::boxMesh({3.013, 4.021, 2.007}, {13.013, 14.021, 12.007}), 1);
  EXPECT_NEAR(renderedVolume(w), 1000.0, 1000.0 * 0.005);
}

TEST(VoxelVolume, SphereMatchesAnalyticVolume) {
  auto w = testing::emptyWorld(600, 0.02, {50, 50, 50});
  const double r = 8;
  testing::addObject(w, "sphere", testing::sphereMesh({20, 20, 20}, r, 256), 1);
  EXPECT_NEAR(renderedVolume(w), 4.0 / 3.0 * M_PI * r * r * r, 4.0 / 3.0 * M_PI * r * r * r * 0.005);
}

TEST(VoxelVolume, ClosedRealMeshMatchesMeshVolume) {
  auto mesh = geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/meshes/bunny-closed-6k.obj");
  // Scale the bunny to about 40 mm and move it into the build volume.
  auto b = mesh.bounds();
  const double s = 40.0 / (b.hi - b.lo).z;
  for (auto& p : mesh.positions) p = (p - b.lo) * s + glm::dvec3(5);
  const double expected = mesh.enclosedVolume();
  auto w = testing::emptyWorld(600, 0.03, {60, 60, 60});
  testing::addObject(w, "bunny", std::move(mesh), 1);
  EXPECT_NEAR(renderedVolume(w), expected, expected * 0.005);
}

TEST(VoxelVolume, VoxelCentreOnAFaceBelongsToTheSolidStartingThere) {
  // Faces exactly on voxel centres: the voxel-centre rule puts a centre on
  // the low face inside and a centre on the high face outside, so a cube of
  // 10 voxels spans exactly 10 voxels per axis.
  auto w = testing::emptyWorld(254, 0.1, {10, 10, 10});  // 0.1 mm voxels
  testing::addObject(w, "cube", testing::boxMesh({1.05, 1.05, 1.05}, {2.05, 2.05, 2.05}), 1);
  MemorySink sink;
  engine::render(w, {}, sink);
  EXPECT_EQ(sink.count(1), 1000);
}

}  // namespace
}  // namespace openfab
