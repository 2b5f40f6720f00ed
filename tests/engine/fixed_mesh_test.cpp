// A snapped mesh (voxel/fixed_mesh.h) voxelizes exactly as the same
// triangles snapped one by one, in a fraction of the memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "core/geometry/mesh_reader.h"
#include "core/voxel/fixed_mesh.h"
#include "core/voxel/parity_voxelizer.h"

namespace openfab {
namespace {

bool sameCrossing(const voxel::Crossing& a, const voxel::Crossing& b) { return a.row == b.row && a.column == b.column; }

// The bunny `sizeMm` long in x, snapped as one mesh and one triangle at a
// time; `vertexBytes` is what the mesh should spend on a vertex.
void expectTheCrossingsOfItsTrianglesSnappedOneByOne(double sizeMm, std::size_t vertexBytes) {
  geometry::TriangleMesh bunny = geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/meshes/bunny-closed-6k.obj");
  // Moved off the lattice.
  voxel::VoxelFrame frame;
  frame.voxelSizeMm = {0.0847, 0.0423, 0.03};
  geometry::Box3 box;
  for (const auto& p : bunny.positions) box.extend(p);
  const double scale = sizeMm / (box.hi.x - box.lo.x);
  for (auto& p : bunny.positions) p = (p - box.lo) * scale + glm::dvec3(1.013, 1.0071, 1.0037);

  const voxel::FixedMesh mesh(bunny.positions, 0, bunny.positions.size(), bunny.triangles, frame);
  std::vector<voxel::FixedTriangle> one;
  for (const auto& t : bunny.triangles)
    if (auto f = voxel::FixedTriangle::make(bunny.positions[t[0]], bunny.positions[t[1]], bunny.positions[t[2]], frame))
      one.push_back(*f);
  ASSERT_EQ(mesh.size(), one.size());
  ASSERT_GT(mesh.size(), 1000u);
  std::vector<std::uint32_t> all(one.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;

  int first = std::numeric_limits<int>::max(), last = std::numeric_limits<int>::min();
  for (const auto& t : one) first = std::min(first, t.firstLayer), last = std::max(last, t.lastLayer);
  EXPECT_EQ(mesh.firstLayer(), first);
  EXPECT_EQ(mesh.lastLayer(), last);

  std::size_t crossings = 0;
  for (int layer = first; layer <= last; ++layer) {
    const voxel::LayerWindow window{layer, 0, 1000, 0, 1000};
    std::vector<voxel::Crossing> a, b;
    voxel::collectCrossings(mesh, window, a);
    voxel::collectCrossings(one, all, window, b);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end(), sameCrossing)) << "layer " << layer;
    crossings += a.size();
  }
  EXPECT_GT(crossings, 10000u);
  // Each triangle is as FixedTriangle::make makes it, oriented the same
  // way, and they come in order of their last layer.
  using Key = std::tuple<std::array<std::int32_t, 3>, std::array<std::int32_t, 3>, std::array<std::int32_t, 3>, int, int>;
  auto key = [](const voxel::FixedTriangle& t) {
    return Key{{t.x[0], t.x[1], t.x[2]}, {t.y[0], t.y[1], t.y[2]}, {t.z[0], t.z[1], t.z[2]}, t.firstLayer, t.lastLayer};
  };
  std::vector<Key> fromMesh, fromOne;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    fromMesh.push_back(key(mesh.triangle(i)));
    if (i > 0) EXPECT_LE(mesh.triangle(i - 1).lastLayer, mesh.triangle(i).lastLayer) << i;
  }
  for (const auto& t : one) fromOne.push_back(key(t));
  std::sort(fromMesh.begin(), fromMesh.end());
  std::sort(fromOne.begin(), fromOne.end());
  EXPECT_EQ(fromMesh, fromOne);
  EXPECT_EQ(mesh.bytes(), mesh.vertexCount() * vertexBytes + mesh.size() * 6);
  EXPECT_LT(mesh.bytes(), one.size() * sizeof(voxel::FixedTriangle) / 3);
}

TEST(FixedMesh, GivesTheCrossingsOfItsTrianglesSnappedOneByOne) {
  // Triangles about a voxel, as micro triangles are: 16-bit offsets.
  expectTheCrossingsOfItsTrianglesSnappedOneByOne(4.0, 6);
}

TEST(FixedMesh, AMeshWiderThan256VoxelsKeepsFullCoordinates) {
  expectTheCrossingsOfItsTrianglesSnappedOneByOne(30.0, 12);
}

TEST(FixedMesh, DropsWhatTheStreamHasPassedAndKeepsTheCrossingsAbove) {
  geometry::TriangleMesh bunny = geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/meshes/bunny-closed-6k.obj");
  voxel::VoxelFrame frame;
  frame.voxelSizeMm = {0.1, 0.1, 0.05};
  for (auto& p : bunny.positions) p = p * 40.0 + glm::dvec3(5.013, 5.0071, 5.0037);
  const voxel::FixedMesh whole(bunny.positions, 0, bunny.positions.size(), bunny.triangles, frame);
  const int first = whole.firstLayer(), last = whole.lastLayer();
  ASSERT_GT(last - first, 20);
  auto crossings = [](const voxel::FixedMesh& m, int layer) {
    std::vector<voxel::Crossing> c;
    voxel::collectCrossings(m, {layer, 0, 100000, 0, 100000}, c);
    std::sort(c.begin(), c.end());
    return c;
  };
  voxel::FixedMesh mesh = whole;
  // A few layers in: less than a quarter has passed, and nothing is copied.
  mesh.dropBelow(first + 2);
  EXPECT_EQ(mesh.size(), whole.size());
  const int middle = (first + last) / 2;
  mesh.dropBelow(middle);
  EXPECT_LT(mesh.size(), whole.size() * 3 / 4);
  EXPECT_LT(mesh.bytes(), whole.bytes() * 3 / 4);
  std::size_t seen = 0;
  for (int layer = middle; layer <= last; ++layer) {
    const auto kept = crossings(mesh, layer), all = crossings(whole, layer);
    ASSERT_TRUE(std::equal(kept.begin(), kept.end(), all.begin(), all.end(), sameCrossing)) << "layer " << layer;
    seen += all.size();
  }
  EXPECT_GT(seen, 1000u);
  mesh.dropBelow(last + 1);
  EXPECT_EQ(mesh.size(), 0u);
  EXPECT_EQ(mesh.bytes(), 0u);
}

TEST(FixedMesh, KeepsOnlyTheVerticesOfTrianglesThatCutALayer) {
  // Two triangles in one layer slab (cut no layer centre) and one that
  // spans layers: only the last one's corners stay.
  voxel::VoxelFrame frame;
  frame.voxelSizeMm = {0.1, 0.1, 0.1};
  const std::vector<glm::dvec3> points = {{1, 1, 1.01}, {2, 1, 1.02}, {1, 2, 1.03}, {2, 2, 1.04},
                                          {1, 1, 0.5},  {1, 2, 1.5},  {1, 1.5, 2.5}};
  const voxel::FixedMesh mesh(points, 0, points.size(), {{0, 1, 2}, {1, 3, 2}, {4, 5, 6}}, frame);
  ASSERT_EQ(mesh.size(), 1u);
  EXPECT_EQ(mesh.vertexCount(), 3u);
  EXPECT_EQ(mesh.firstLayer(), 5);
  EXPECT_EQ(mesh.lastLayer(), 24);
}

TEST(FixedMesh, RefusesMoreVerticesThanItsIndicesName) {
  const std::vector<glm::dvec3> points(voxel::FixedMesh::kMaxVertices + 1, glm::dvec3(1.0));
  EXPECT_THROW(voxel::FixedMesh(points, 0, points.size(), {}, voxel::VoxelFrame{}), std::length_error);
}

}  // namespace
}  // namespace openfab
