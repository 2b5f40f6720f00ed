// Nearest-surface queries against brute force over every triangle, on
// real meshes, near and far, with and without the chained radius bound.
#include <gtest/gtest.h>

#include <random>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <glm/geometric.hpp>

#include "core/fablet/nearest_cells.h"
#include "core/fablet/nearest_surface.h"
#include "core/geometry/mesh_reader.h"

namespace openfab::fablet {
namespace {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

Mesh load(const std::string& file) {
  const geometry::TriangleMesh m = geometry::readMeshFile(std::string(OPENFAB_SAMPLES) + "/meshes/" + file);
  Mesh out;
  for (const auto& p : m.positions) out.positions.emplace_back(p);
  out.triangles = m.triangles;
  return out;
}

NearestPoint bruteForce(const Mesh& m, const glm::vec3& p) {
  NearestPoint best;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    NearestPoint c = NearestSurface::closestOnTriangle(p, m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]]);
    if (c.distance < best.distance) {
      c.triangle = t;
      best = c;
    }
  }
  return best;
}

TEST(ClosestOnTriangle, RegionsOfTheTriangle) {
  const glm::vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  auto at = [&](glm::vec3 p) { return NearestSurface::closestOnTriangle(p, a, b, c); };
  EXPECT_FLOAT_EQ(at({0.5f, 0.5f, 3}).distance, 3);  // face interior
  EXPECT_FLOAT_EQ(at({0.5f, 0.5f, 3}).weights.x, 0.5f);
  EXPECT_FLOAT_EQ(at({-1, -1, 0}).distance, std::sqrt(2.0f));  // vertex a
  EXPECT_FLOAT_EQ(at({1, -2, 0}).distance, 2);                  // edge ab
  EXPECT_FLOAT_EQ(at({1, -2, 0}).weights.y, 0.5f);
  EXPECT_FLOAT_EQ(at({2, 2, 0}).distance, std::sqrt(2.0f));     // edge bc
  EXPECT_FLOAT_EQ(at({2, 2, 0}).point.x, 1);
}

TEST(NearestSurface, EmbreeLeavesTheProcessParallelism) {
  // Embree on TBB turns a "threads=" device setting into a process-wide
  // tbb::global_control; that once left every render on one core.
  const Mesh m = load("bunny-closed-6k.obj");
  NearestSurface surface(m.positions, m.triangles);
  EXPECT_GT(surface.query(glm::vec3(1000.0f)).distance, 0.0f);
  // TBB's own count (the process's CPU mask), not the machine's cores.
  EXPECT_GE(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism),
            std::size_t(tbb::info::default_concurrency()));
}

class NearestOnMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(NearestOnMesh, MatchesBruteForceNearAndFar) {
  const Mesh m = load(GetParam());
  geometry::Box3 box;
  for (const auto& p : m.positions) box.extend(glm::dvec3(p));
  const glm::vec3 lo(box.lo), size(box.size());
  NearestSurface surface(m.positions, m.triangles);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.5f, 1.5f);  // inside the box and up to half its size outside
  for (int i = 0; i < 300; ++i) {
    const glm::vec3 p = lo + glm::vec3(u(rng), u(rng), u(rng)) * size;
    const NearestPoint expected = bruteForce(m, p);
    const NearestPoint got = surface.query(p);
    ASSERT_NEAR(got.distance, expected.distance, 1e-4f * (1 + expected.distance)) << GetParam() << " point " << i;
    // Where two triangles are equally near the answer may be either; the
    // point itself must be as near.
    ASSERT_NEAR(glm::length(got.point - p), expected.distance, 1e-4f * (1 + expected.distance));
  }
  // Far away the answer is still exact (any distance).
  const glm::vec3 far = lo + glm::vec3(10, -7, 3) * size;
  EXPECT_NEAR(surface.query(far).distance, bruteForce(m, far).distance, 1e-3f * bruteForce(m, far).distance);
}

TEST_P(NearestOnMesh, ChainedRadiusGivesTheUnboundedAnswer) {
  const Mesh m = load(GetParam());
  geometry::Box3 box;
  for (const auto& p : m.positions) box.extend(glm::dvec3(p));
  NearestSurface surface(m.positions, m.triangles);
  // A row of points across the middle of the box, as the volume stage walks
  // a span: each query's radius is the last distance plus the step.
  const glm::vec3 centre((box.lo + box.hi) * 0.5);
  const float step = float(box.size().x) / 200;
  float radius = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 200; ++i) {
    const glm::vec3 p(float(box.lo.x) + step * (i + 0.5f), centre.y, centre.z);
    const NearestPoint chained = surface.query(p, radius);
    EXPECT_FLOAT_EQ(chained.distance, surface.query(p).distance) << i;
    radius = (chained.distance + step) * 1.0001f + 1e-5f;
  }
}

TEST_P(NearestOnMesh, CellCandidatesGiveTheBruteForceDistanceOnTheVoxelLattice) {
  const Mesh m = load(GetParam());
  geometry::Box3 box;
  for (const auto& p : m.positions) box.extend(glm::dvec3(p));
  NearestSurface surface(m.positions, m.triangles);
  // A lattice whose voxels are 1/60 of the mesh's size: the surface, the
  // deep inside and well outside (the box grown by half its size).
  voxel::VoxelFrame frame;
  frame.voxelSizeMm = glm::dvec3(std::max({box.size().x, box.size().y, box.size().z}) / 60);
  const glm::ivec3 lo(glm::floor((box.lo - 0.5 * box.size()) / frame.voxelSizeMm));
  const glm::ivec3 hi(glm::ceil((box.hi + 0.5 * box.size()) / frame.voxelSizeMm));
  std::mt19937 rng(11);
  std::vector<glm::ivec3> voxels;
  for (int i = 0; i < 400; ++i)
    voxels.push_back({std::uniform_int_distribution<int>(lo.x, hi.x)(rng), std::uniform_int_distribution<int>(lo.y, hi.y)(rng),
                      std::uniform_int_distribution<int>(lo.z, hi.z)(rng)});
  // Whole runs along x too, as the volume stage queries them.
  for (int x = lo.x; x <= hi.x; ++x) voxels.push_back({x, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2});
  NearestCells cells(surface, frame);
  cells.prepare(voxels);
  // With a band of 3 voxels, answers within it are the same; farther
  // voxels may get any point farther than the band. With a first step of
  // 1.5 voxels too, voxels nearer than it may get any point that near.
  const float band = 3 * float(frame.voxelSizeMm.x), step = 1.5f * float(frame.voxelSizeMm.x);
  NearestCells banded(surface, frame, {band, 0});
  NearestCells stepped(surface, frame, {band, step});
  banded.prepare(voxels);
  stepped.prepare(voxels);
  int within = 0, beyond = 0, near = 0;
  for (const glm::ivec3& v : voxels) {
    SCOPED_TRACE(std::string(GetParam()) + " voxel " + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z));
    const glm::vec3 p((glm::dvec3(v) + 0.5) * frame.voxelSizeMm);
    const float expected = bruteForce(m, p).distance;
    const float exact = cells.query(v).distance;
    ASSERT_NEAR(exact, expected, 1e-4f * (1 + expected));
    const float b = banded.query(v).distance;
    const NearestPoint s = stepped.query(v);
    if (expected <= band) {
      ++within;
      ASSERT_EQ(b, exact);
      if (s.distance < step) {
        ++near;
        ASSERT_GE(s.distance, exact);  // a real surface point, if not the nearest
        ASSERT_NEAR(glm::length(s.point - p), s.distance, 1e-4f);
      } else {
        ASSERT_EQ(s.distance, exact);
      }
    } else {
      ++beyond;
      ASSERT_GT(b, band);
      ASSERT_GT(s.distance, band);
    }
  }
  EXPECT_GT(cells.cellCount(), 50u);
  EXPECT_GT(within, 20);
  EXPECT_GT(near, 10);
  EXPECT_GT(beyond, 200);
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, NearestOnMesh,
                         ::testing::Values("bunny-closed-6k.obj", "armadillo-closed-29k.obj", "fandisk.obj"));

}  // namespace
}  // namespace openfab::fablet
