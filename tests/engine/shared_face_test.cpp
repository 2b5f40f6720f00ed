// Parts that share a face get neither a gap nor an overlap.
#include <gtest/gtest.h>

#include "tests/support/test_worlds.h"

namespace openfab {
namespace {

using testing::MemorySink;

TEST(SharedFace, TwoCubesSharingAFaceHaveNoGapAndNoOverlap) {
  auto w = testing::emptyWorld(600, 0.02, {40, 40, 40});
  testing::addObject(w, "left", testing::boxMesh({2.003, 2.007, 2.011}, {7.3, 9.1, 9.1}), 1);
  testing::addObject(w, "right", testing::boxMesh({7.3, 2.007, 2.011}, {12.6, 9.1, 9.1}), 2);
  auto both = testing::emptyWorld(600, 0.02, {40, 40, 40});
  testing::addObject(both, "union", testing::boxMesh({2.003, 2.007, 2.011}, {12.6, 9.1, 9.1}), 1);

  MemorySink parts, whole;
  engine::render(w, {}, parts);
  engine::render(both, {}, whole);
  // Every voxel of the union box is owned by exactly one part: the parts
  // together cover it (no gap), and since the parts are rendered with equal
  // priority an overlap would show as fewer voxels than the union.
  EXPECT_EQ(parts.count(1) + parts.count(2), whole.count(1));
  EXPECT_GT(parts.count(1), 0);
  EXPECT_GT(parts.count(2), 0);
}

TEST(SharedFace, ObliqueCutThroughACubeTilesItExactly) {
  // Split a cube along the plane through two opposite edges into two
  // prisms, triangulated differently; each part alone plus the other alone
  // must give the cube, voxel for voxel.
  const glm::dvec3 lo(3.1, 2.9, 3.3), hi(11.7, 12.2, 10.4);
  auto prism = [&](bool upper) {
    geometry::TriangleMesh m;
    // Corners of the cube; the cut plane contains edges (x=lo, z=lo) and (x=hi, z=hi).
    glm::dvec3 c[8];
    for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    // Lower prism: corners 0,1,2,3 (z=lo) and 5,7 (x=hi,z=hi); upper: 4,6 (x=lo,z=hi), 0,2, 5,7.
    std::vector<int> v = upper ? std::vector<int>{0, 2, 4, 6, 5, 7} : std::vector<int>{0, 2, 1, 3, 5, 7};
    for (int i : v) m.positions.push_back(c[i]);
    // Two triangles + three quads of a triangular prism: (a0,a1,a2) ends at y=lo and y=hi.
    // Vertex order in m.positions: 0:c0 1:c2 2:cA 3:cA' 4:c5 5:c7 where (cA, cA') = (c4,c6) or (c1,c3).
    auto tri = [&](int a, int b, int d) { m.triangles.push_back({std::uint32_t(a), std::uint32_t(b), std::uint32_t(d)}); };
    tri(0, 2, 4);  // y = lo end
    tri(1, 5, 3);  // y = hi end
    auto quad = [&](int a, int b, int d, int e, bool diag) {
      if (diag) { tri(a, b, d); tri(a, d, e); } else { tri(a, b, e); tri(b, d, e); }
    };
    quad(0, 1, 3, 2, upper);   // face through c0-c2 and the other cube face
    quad(2, 3, 5, 4, !upper);  // face through cA and c5
    quad(0, 4, 5, 1, upper);   // the cut plane, triangulated differently per part
    return m;
  };
  auto w = testing::emptyWorld(600, 0.025, {20, 20, 20});
  testing::addObject(w, "lower", prism(false), 1);
  testing::addObject(w, "upper", prism(true), 2);
  auto cube = testing::emptyWorld(600, 0.025, {20, 20, 20});
  testing::addObject(cube, "cube", testing::boxMesh(lo, hi), 1);
  MemorySink parts, whole;
  engine::render(w, {}, parts);
  engine::render(cube, {}, whole);
  EXPECT_GT(parts.count(1), 0);
  EXPECT_GT(parts.count(2), 0);
  EXPECT_EQ(parts.count(1) + parts.count(2), whole.count(1));
  // Voxel for voxel: wherever the cube is, exactly one part is.
  std::int64_t mismatches = 0;
  for (const auto& [layer, slots] : whole.layers())
    for (int y = 0; y < whole.info().height; ++y)
      for (int x = 0; x < whole.info().width; ++x) {
        const int i = x + int(whole.info().originVoxel[0]), j = y + int(whole.info().originVoxel[1]);
        const bool inCube = slots[std::size_t(y) * whole.info().width + x] != 0;
        const bool inParts = parts.at(i, j, layer) != 0;
        mismatches += inCube != inParts;
      }
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace openfab
