#include "core/export/surface_mesh_sink.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.h"
#include "core/geometry/mesh_check.h"
#include "core/geometry/mesh_reader.h"
#include "export_test_support.h"
#include "synthetic_print.h"

namespace openfab::exporter {
namespace {

using testing::feed;
using testing::makeTwoMaterialPrint;
using testing::readBytes;
using testing::scratchFolder;

const char* kRed = "part_m1_Red.stl";
const char* kBlack = "part_m2_Black.stl";

std::filesystem::path exportMeshes(const std::string& name, int slabLayers, int size = 24) {
  auto dir = scratchFolder(name);
  SurfaceMeshSink sink({dir, false, "test"}, 0);
  feed(sink, makeTwoMaterialPrint(size), slabLayers);
  return dir;
}

TEST(SurfaceMeshSink, WritesOneClosedManifoldStlPerModelMaterialAndNoSupport) {
  auto dir = exportMeshes("closed", 5);
  EXPECT_EQ(testing::listFiles(dir), (std::vector<std::string>{"part.3mf", kRed, kBlack}));
  for (const char* stl : {kRed, kBlack}) {
    auto verdict = testing::runAdmesh(dir / stl);
    EXPECT_TRUE(verdict.closedManifold()) << stl << "\n" << verdict.output;
    auto report = geometry::checkMesh(geometry::readMeshFile(dir / stl));
    EXPECT_TRUE(report.closed()) << stl << ": " << report.summary();
    EXPECT_EQ(report.degenerateTriangles, 0);
  }
  // Black is a box inside the sphere plus a separate ring: two parts.
  EXPECT_EQ(testing::runAdmesh(dir / kBlack).parts, 2);
}

TEST(SurfaceMeshSink, EnclosedVolumeMatchesTheVoxels) {
  const auto print = makeTwoMaterialPrint(24);
  auto dir = scratchFolder("volume");
  SurfaceMeshSink sink({dir, false, "test"}, 0);
  feed(sink, print, 7);
  const auto counts = print.slotCounts();
  const double voxelMm3 = 0.1 * 0.1 * 0.1;
  const double red = geometry::readMeshFile(dir / kRed).enclosedVolume();
  const double black = geometry::readMeshFile(dir / kBlack).enclosedVolume();
  // The red mesh is the sphere's outer surface plus the inner box's surface
  // (a hole), so it encloses the red voxels; marching cubes cuts corners,
  // losing under a tenth of such small solids.
  EXPECT_NEAR(red, counts[1] * voxelMm3, 0.1 * counts[1] * voxelMm3);
  EXPECT_NEAR(black, counts[2] * voxelMm3, 0.1 * counts[2] * voxelMm3);
}

// lib3mf stamps the zip entries with the time of writing, so 3MFs are
// compared by content.
void expectSameThreeMf(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto ma = geometry::readWith3mf(a), mb = geometry::readWith3mf(b);
  EXPECT_EQ(ma.positions, mb.positions);
  EXPECT_EQ(ma.triangles, mb.triangles);
  EXPECT_EQ(ma.triangleMaterial, mb.triangleMaterial);
}

TEST(SurfaceMeshSink, OutputDoesNotDependOnSlabSize) {
  auto one = exportMeshes("slab1", 1);
  auto some = exportMeshes("slab4", 4);
  auto all = exportMeshes("slaball", 1000);
  for (const char* f : {kRed, kBlack}) {
    EXPECT_FALSE(readBytes(all / f).empty());
    EXPECT_EQ(readBytes(one / f), readBytes(all / f)) << f;
    EXPECT_EQ(readBytes(some / f), readBytes(all / f)) << f;
  }
  expectSameThreeMf(one / "part.3mf", all / "part.3mf");
  expectSameThreeMf(some / "part.3mf", all / "part.3mf");
}

TEST(SurfaceMeshSink, ThreeMfLoadsInLib3mfWithBothMaterials) {
  auto dir = exportMeshes("threemf", 6);
  auto mesh = geometry::readWith3mf(dir / "part.3mf");
  ASSERT_EQ(mesh.fileMaterials.size(), 2u);
  EXPECT_EQ(mesh.fileMaterials[0].name, "Red");
  EXPECT_EQ(mesh.fileMaterials[1].name, "Black");
  auto red = geometry::readMeshFile(dir / kRed);
  auto black = geometry::readMeshFile(dir / kBlack);
  EXPECT_EQ(mesh.triangles.size(), red.triangles.size() + black.triangles.size());
  // Each object is closed on its own (together they share the surface
  // where black sits inside red).
  for (int material = 0; material < 2; ++material) {
    geometry::TriangleMesh part;
    part.positions = mesh.positions;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      if (mesh.triangleMaterial[t] == material) part.triangles.push_back(mesh.triangles[t]);
    EXPECT_TRUE(geometry::checkMesh(part).closed()) << material << ": " << geometry::checkMesh(part).summary();
  }
  // Same geometry as the STLs, in millimetres of the build volume.
  EXPECT_NEAR(mesh.enclosedVolume(), red.enclosedVolume() + black.enclosedVolume(), 1e-3);
}

TEST(SurfaceMeshSink, ResumeAfterACrashGivesTheSameFiles) {
  const auto print = makeTwoMaterialPrint(24);
  auto reference = exportMeshes("resume-reference", 4);
  auto dir = scratchFolder("resume");
  {
    SurfaceMeshSink crashed({dir, false, "test"}, 0);
    feed(crashed, print, 4, true, 3);  // dies after 3 slabs
  }
  SurfaceMeshSink resumed({dir, true, "test"}, 0);
  resumed.begin(print.info);
  EXPECT_EQ(resumed.resumeFromLayer(), 12);
  feed(resumed, print, 4, false);
  for (const char* f : {kRed, kBlack}) EXPECT_EQ(readBytes(dir / f), readBytes(reference / f)) << f;
  expectSameThreeMf(dir / "part.3mf", reference / "part.3mf");
  EXPECT_EQ(testing::listFiles(dir), testing::listFiles(reference));
}

TEST(SurfaceMeshSink, WithoutResumeAStaleJournalIsIgnored) {
  const auto print = makeTwoMaterialPrint(24);
  auto dir = scratchFolder("stale");
  {
    SurfaceMeshSink crashed({dir, false, "test"}, 0);
    feed(crashed, print, 4, true, 2);
  }
  SurfaceMeshSink fresh({dir, false, "test"}, 0);
  fresh.begin(print.info);
  EXPECT_EQ(fresh.resumeFromLayer(), -1);
}

TEST(SurfaceMeshSink, RefusesMoreTrianglesThanThePrinterDriverTakes) {
  auto dir = scratchFolder("limit");
  SurfaceMeshSink sink({dir, false, "test"}, 100);
  EXPECT_THROW(feed(sink, makeTwoMaterialPrint(24), 4), InputError);
}

TEST(SurfaceMeshSink, UnwritableFolderIsAnInputError) {
  auto dir = scratchFolder("unwritable");
  std::ofstream(dir / "file") << "x";
  SurfaceMeshSink sink({dir / "file" / "out", false, "test"}, 0);
  try {
    sink.begin(makeTwoMaterialPrint(8).info);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("file/out"), std::string::npos) << e.what();
  }
}

TEST(SurfaceMeshSink, FullDiskLeavesNoMeshThatLooksComplete) {
  const auto print = makeTwoMaterialPrint(24);
  auto dir = scratchFolder("fulldisk");
  SurfaceMeshSink sink({dir, false, "test"}, 0);
  feed(sink, print, 4, true, 6);  // all 6 slabs, but not finish()
  {
    testing::FileSizeLimit limit(20000);  // the STLs are larger than this
    EXPECT_THROW(sink.finish({}), InputError);
  }
  for (const auto& f : testing::listFiles(dir)) EXPECT_EQ(f.find(".stl"), std::string::npos) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "part.3mf"));
}

}  // namespace
}  // namespace openfab::exporter
