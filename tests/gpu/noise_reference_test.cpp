// Properties of the C++ reference noises (the GPU is checked against them
// in stdlib_equivalence_test.cpp).
#include "core/gpu/reference/noise.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/gpu/reference/hash.h"

namespace openfab::gpu::reference {
namespace {

std::vector<glm::vec3> randomPoints(std::size_t n, float range) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-range, range);
  std::vector<glm::vec3> points(n);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  return points;
}

// Range and spread over many points: noise must be bounded and not flat.
template <class F>
void expectBoundedAndVaried(F noise, float bound) {
  float lo = 1e9f, hi = -1e9f;
  double sum = 0, sum2 = 0;
  const auto points = randomPoints(20000, 50.0f);
  for (glm::vec3 p : points) {
    float v = noise(p);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    sum2 += double(v) * v;
  }
  const double mean = sum / points.size();
  const double stddev = std::sqrt(sum2 / points.size() - mean * mean);
  EXPECT_GE(lo, -bound);
  EXPECT_LE(hi, bound);
  EXPECT_LT(std::abs(mean), 0.05);
  EXPECT_GT(stddev, 0.12);
  EXPECT_GT(hi - lo, 1.0f);
}

TEST(NoiseReference, HashIsAFixedMixOfItsInput) {
  EXPECT_NE(hash(1u), hash(2u));
  EXPECT_EQ(hash(3u, 4u, 5u), hash(3u + hash(4u + hash(5u))));
  EXPECT_EQ(hash(glm::ivec3(-1, 2, -3)), hash(0xffffffffu, 2u, 0xfffffffdu));
  EXPECT_LT(hashToUnit(0xffffffffu), 1.0f);
  EXPECT_EQ(hashToUnit(0u), 0.0f);
}

TEST(NoiseReference, LatticeGradientsAreEvenlySpread) {
  // Noise takes gradients from the top four bits of the lattice hash; over
  // a block of cells every one of the 16 must be about equally common.
  int counts[16] = {};
  for (int x = -20; x < 20; ++x)
    for (int y = -20; y < 20; ++y)
      for (int z = -20; z < 20; ++z) ++counts[latticeHash(glm::ivec3(x, y, z)) >> 28];
  for (int c : counts) EXPECT_NEAR(c, 64000 / 16, 64000 / 16 / 10);
  int counts2[8] = {};
  for (int x = -100; x < 100; ++x)
    for (int y = -100; y < 100; ++y) ++counts2[latticeHash(glm::ivec2(x, y)) >> 29];
  for (int c : counts2) EXPECT_NEAR(c, 40000 / 8, 40000 / 8 / 10);
}

TEST(NoiseReference, PerlinVanishesOnTheLattice) {
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y) {
      EXPECT_EQ(perlin(glm::vec3(x, y, x - y)), 0.0f);
      EXPECT_EQ(perlin(glm::vec2(x, y)), 0.0f);
    }
}

TEST(NoiseReference, NoisesAreBoundedAndVaried) {
  expectBoundedAndVaried([](glm::vec3 p) { return perlin(p); }, 1.05f);
  expectBoundedAndVaried([](glm::vec3 p) { return perlin(glm::vec2(p)); }, 1.0f);
  expectBoundedAndVaried([](glm::vec3 p) { return simplex(p); }, 1.05f);
  expectBoundedAndVaried([](glm::vec3 p) { return simplex(glm::vec2(p)); }, 1.3f);
}

TEST(NoiseReference, NoisesAreContinuous) {
  const glm::vec3 step(1e-3f, -7e-4f, 5e-4f);
  for (glm::vec3 p : randomPoints(2000, 10.0f)) {
    EXPECT_NEAR(perlin(p), perlin(p + step), 2e-2f);
    EXPECT_NEAR(simplex(p), simplex(p + step), 3e-2f);
    EXPECT_NEAR(perlin(glm::vec2(p)), perlin(glm::vec2(p + step)), 2e-2f);
    EXPECT_NEAR(simplex(glm::vec2(p)), simplex(glm::vec2(p + step)), 3e-2f);
    EXPECT_NEAR(worley(p).x, worley(p + step).x, 3e-3f);
  }
}

TEST(NoiseReference, FractalsSumScaledOctaves) {
  for (glm::vec3 p : randomPoints(200, 5.0f)) {
    EXPECT_EQ(fbm(p, 1, 2.0f, 0.5f), perlin(p));
    EXPECT_FLOAT_EQ(fbm(p, 2, 2.0f, 0.5f), perlin(p) + 0.5f * perlin(p * 2.0f));
    EXPECT_FLOAT_EQ(turbulence(p, 2, 3.0f, 0.25f), std::abs(perlin(p)) + 0.25f * std::abs(perlin(p * 3.0f)));
    EXPECT_GE(turbulence(glm::vec2(p), 4, 2.0f, 0.5f), 0.0f);
    EXPECT_EQ(fbm(p, 0, 2.0f, 0.5f), 0.0f);
    EXPECT_EQ(fbm(p, 1000, 2.0f, 0.5f), fbm(p, kMaxOctaves, 2.0f, 0.5f));
  }
}

TEST(NoiseReference, WorleyDistancesAreOrderedAndLocal) {
  for (glm::vec3 p : randomPoints(2000, 20.0f)) {
    glm::vec2 f3 = worley(p);
    glm::vec2 f2 = worley(glm::vec2(p));
    EXPECT_GE(f3.x, 0.0f);
    EXPECT_LE(f3.x, f3.y);
    // The own cell's feature point is at most a cell diagonal away.
    EXPECT_LE(f3.x, std::sqrt(3.0f));
    EXPECT_LE(f2.x, f2.y);
    EXPECT_LE(f2.x, std::sqrt(2.0f));
  }
}

}  // namespace
}  // namespace openfab::gpu::reference
