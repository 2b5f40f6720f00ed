// Patches held as paths come back bit for bit, in whatever order they are
// asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <stdexcept>

#include "core/geometry/mesh_reader.h"
#include "core/tessellate/patch_path.h"

namespace openfab::tessellate {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

bool sameBits(const Patch& a, const Patch& b) {
  if (a.triangle != b.triangle) return false;
  for (int k = 0; k < 3; ++k) {
    const PatchCorner &p = a.corners[k], &q = b.corners[k];
    if (std::memcmp(&p.weights, &q.weights, sizeof p.weights) != 0 || p.corner != q.corner || p.edge != q.edge ||
        std::memcmp(&p.along, &q.along, sizeof p.along) != 0)
      return false;
  }
  return true;
}

// Every patch of every triangle, with its path, split depth first as
// splitTriangle splits.
void allPatches(const SurfaceFrames& frames, double maxEdge, const Patch& p, const PatchPath& path,
                std::vector<std::pair<Patch, PatchPath>>& out) {
  Pieces pieces;
  const int count = splitOnce(frames, p, maxEdge, path.depth, pieces);
  if (count == 0) out.push_back({p, path});
  for (int i = 0; i < count; ++i) allPatches(frames, maxEdge, pieces[i], path.child(i), out);
}

TEST(PatchPath, PatchesMadeFromTheirPathsAreTheSplitPatchesInAnyOrder) {
  // Some of the bunny's triangles, at 120 mm and 0.1 mm patches, and a
  // 100 mm sliver of a triangle beside them, whose patches lie eleven
  // and more splits deep.
  auto mesh = geometry::readMeshFile(kSamples + "/meshes/bunny-closed-6k.obj");
  const double scale = 120.0 / mesh.bounds().size().y;
  for (glm::dvec3& q : mesh.positions) q *= scale;
  const auto v = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {{0, 0, 200}, {100, 0, 200}, {0, 0.15, 200}});
  mesh.triangles.push_back({v, v + 1, v + 2});
  const SurfaceFrames frames(mesh, mesh.positions);
  const double maxEdge = 0.1;
  std::vector<std::uint32_t> triangles;
  for (std::uint32_t t = 0; t < frames.triangleCount(); t += 97) triangles.push_back(t);
  triangles.push_back(frames.triangleCount() - 1);
  std::vector<std::pair<Patch, PatchPath>> all;
  for (std::uint32_t t : triangles) allPatches(frames, maxEdge, wholeTriangle(t), PatchPath::whole(t), all);
  int deepest = 0;
  for (const auto& [patch, path] : all) deepest = std::max<int>(deepest, path.depth);
  EXPECT_GE(deepest, 11) << all.size();

  std::vector<Patch> split;
  for (std::uint32_t t : triangles) splitTriangle(frames, t, maxEdge, split);
  ASSERT_EQ(split.size(), all.size());
  PatchMaker inOrder(frames, maxEdge);
  for (std::size_t k = 0; k < all.size(); ++k) {
    ASSERT_TRUE(sameBits(all[k].first, split[k])) << k;
    ASSERT_TRUE(sameBits(inOrder.make(all[k].second), split[k])) << k;
  }
  // Out of order, the maker's chain of ancestors is mostly of another
  // triangle or parts from the new path high up.
  std::mt19937 random(7);
  std::shuffle(all.begin(), all.end(), random);
  PatchMaker shuffled(frames, maxEdge);
  for (std::size_t k = 0; k < all.size(); ++k) ASSERT_TRUE(sameBits(shuffled.make(all[k].second), all[k].first)) << k;
}

TEST(PatchPath, LevelsPastThirtyTwoKeepTheirPieces) {
  PatchPath path = PatchPath::whole(3);
  for (int level = 0; level < 61; ++level) path = path.child((level * 7 + 1) % 4);
  ASSERT_EQ(path.depth, 61);
  for (int level = 0; level < 61; ++level) EXPECT_EQ(path.pieceAt(level), (level * 7 + 1) % 4) << level;
}

TEST(PatchPath, APathToAPieceThatIsNotMadeThrows) {
  const auto mesh = geometry::readMeshFile(kSamples + "/meshes/bunny-closed-6k.obj");
  const SurfaceFrames frames(mesh, std::vector<glm::dvec3>(mesh.positions.begin(), mesh.positions.end()));
  // The bunny's triangles are far shorter than 1 m: the whole triangle is
  // the only patch.
  PatchMaker maker(frames, 1000.0);
  EXPECT_TRUE(sameBits(maker.make(PatchPath::whole(0)), wholeTriangle(0)));
  EXPECT_THROW(maker.make(PatchPath::whole(0).child(1)), std::logic_error);
}

}  // namespace
}  // namespace openfab::tessellate
