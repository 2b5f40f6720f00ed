// The memo of displaced patches: displacing a patch it holds runs no
// surface phase and gives the very bits displacing it again would, clamps
// included; it holds what fits its cap, the least recently used going
// first; and a patch is its triangle and corners bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "core/tessellate/displaced_patches.h"
#include "core/tessellate/displacement_memo.h"
#include "tests/support/test_worlds.h"

namespace openfab::tessellate {
namespace {

// Moves every point along z by a ripple of its position, up to twice the
// bound (so some are clamped), and counts the points it is asked for.
class RipplePhase final : public SurfacePhase {
 public:
  RipplePhase(const geometry::TriangleMesh& mesh, std::size_t memoBytes)
      : frames_(mesh, mesh.positions), memo_(memoBytes ? std::make_unique<DisplacementMemo>(memoBytes) : nullptr) {}
  const SurfaceFrames& frames() const override { return frames_; }
  double bound() const override { return 0.5; }
  double triangleBound(std::uint32_t) const override { return 0.5; }
  geometry::Box3 triangleMotion(std::uint32_t) const override {
    geometry::Box3 b;
    b.extend(glm::dvec3(-0.5));
    b.extend(glm::dvec3(0.5));
    return b;
  }
  double microEdge() const override { return 0.4; }
  void displace(std::span<const SurfacePoint> points, std::span<glm::dvec3> out) override {
    displaced += points.size();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const glm::dvec3 p = frames_.position(points[i]);
      out[i] = {0.0, 0.0, std::sin(1.7 * p.x) * std::cos(1.3 * p.y)};
    }
  }
  DisplacementMemo* memo() override { return memo_.get(); }
  std::size_t displaced = 0;

 private:
  SurfaceFrames frames_;
  std::unique_ptr<DisplacementMemo> memo_;
};

std::vector<Patch> patchesOf(const SurfacePhase& phase) {
  std::vector<Patch> patches;
  for (std::uint32_t t = 0; t < phase.frames().triangleCount(); ++t)
    splitTriangle(phase.frames(), t, patchEdge(phase) / 4, patches);
  return patches;
}

TEST(DisplacementMemo, APatchHeldIsNotDisplacedAgainAndGivesTheSameBits) {
  const geometry::TriangleMesh box = testing::boxMesh({0, 0, 0}, {20, 10, 5});
  RipplePhase memo(box, std::size_t(64) << 20), none(box, 0);
  const std::vector<Patch> patches = patchesOf(memo);
  ASSERT_GT(patches.size(), 20u);
  PatternsPerThread patterns;
  DisplacedPatches first, again, fresh;
  displacePatches(memo, patches, patterns, first);
  const std::size_t all = memo.displaced;
  ASSERT_GT(all, 1000u);
  // Half of them again, in another order and beside none new: no point
  // goes through the phase.
  std::vector<Patch> some(patches.rbegin(), patches.rbegin() + patches.size() / 2);
  displacePatches(memo, some, patterns, again);
  EXPECT_EQ(memo.displaced, all);
  displacePatches(none, some, patterns, fresh);
  EXPECT_GT(none.displaced, 0u);
  ASSERT_EQ(again.positions.size(), fresh.positions.size());
  EXPECT_EQ(again.positions, fresh.positions);
  EXPECT_EQ(again.clamped, fresh.clamped);
  std::int64_t clamped = 0;
  for (std::int64_t c : fresh.clamped) clamped += c;
  EXPECT_GT(clamped, 0);  // the bound holds on both paths
  EXPECT_EQ(again.micro.size(), some.size());
  for (std::size_t k = 0; k < some.size(); ++k) EXPECT_EQ(again.micro[k].triangles, fresh.micro[k].triangles);
}

TEST(DisplacementMemo, HoldsWhatFitsItsCapAndDropsTheLeastRecentlyUsedFirst) {
  const geometry::TriangleMesh box = testing::boxMesh({0, 0, 0}, {20, 10, 5});
  RipplePhase phase(box, 0);
  const std::vector<Patch> patches = patchesOf(phase);
  const std::vector<glm::dvec3> positions(100, glm::dvec3(1.0));
  DisplacementMemo probe(std::size_t(1) << 30);
  probe.keep(patches[0], positions, 0);
  const std::size_t one = probe.bytes();
  // Room for three patches of 100 vertices, not four.
  DisplacementMemo memo(3 * one + one / 2);
  for (int k = 0; k < 3; ++k) memo.keep(patches[k], positions, k);
  EXPECT_EQ(memo.patchesHeld(), 3u);
  ASSERT_NE(memo.find(patches[0]), nullptr);  // now the most recently used
  memo.keep(patches[3], positions, 3);
  EXPECT_EQ(memo.patchesHeld(), 3u);
  EXPECT_EQ(memo.find(patches[1]), nullptr);  // the least recently used went
  ASSERT_NE(memo.find(patches[0]), nullptr);
  EXPECT_EQ(memo.find(patches[0])->clamped, 0);
  ASSERT_NE(memo.find(patches[3]), nullptr);
  EXPECT_EQ(memo.find(patches[3])->clamped, 3);
  EXPECT_EQ(memo.find(patches[3])->positions, positions);
  EXPECT_LE(memo.bytes(), 3 * one + one / 2);
  // Keeping a patch again replaces what was held for it.
  memo.keep(patches[3], std::vector<glm::dvec3>(100, glm::dvec3(2.0)), 7);
  EXPECT_EQ(memo.patchesHeld(), 3u);
  EXPECT_EQ(memo.find(patches[3])->clamped, 7);
}

TEST(DisplacementMemo, APatchIsItsTriangleAndCornersBitForBit) {
  const geometry::TriangleMesh box = testing::boxMesh({0, 0, 0}, {20, 10, 5});
  RipplePhase phase(box, 0);
  const Patch patch = patchesOf(phase)[0];
  DisplacementMemo memo(std::size_t(1) << 20);
  memo.keep(patch, std::vector<glm::dvec3>(3, glm::dvec3(0.0)), 0);
  Patch nudged = patch;
  nudged.corners[2].weights.y = std::nextafter(nudged.corners[2].weights.y, 2.0);
  Patch elsewhere = patch;
  elsewhere.triangle += 1;
  EXPECT_NE(memo.find(patch), nullptr);
  EXPECT_EQ(memo.find(nudged), nullptr);
  EXPECT_EQ(memo.find(elsewhere), nullptr);
}

}  // namespace
}  // namespace openfab::tessellate
