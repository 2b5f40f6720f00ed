#pragma once
// C++ reference of shaders/openfl/hash.glsl. Unsigned 32-bit arithmetic
// wraps identically in C++ and GLSL, so these agree with the GPU exactly.
#include <cstdint>

#include <glm/glm.hpp>

namespace openfab::gpu::reference {

// lowbias32 (Chris Wellons' hash-prospector).
constexpr std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

constexpr std::uint32_t hash(std::uint32_t x, std::uint32_t y) { return hash(x + hash(y)); }
constexpr std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return hash(x + hash(y + hash(z)));
}
// Lattice cells: signed coordinates reinterpreted as two's complement.
inline std::uint32_t hash(glm::ivec2 c) { return hash(std::uint32_t(c.x), std::uint32_t(c.y)); }
inline std::uint32_t hash(glm::ivec3 c) {
  return hash(std::uint32_t(c.x), std::uint32_t(c.y), std::uint32_t(c.z));
}

// Noise lattice hash (see ofl_lattice_hash in hash.glsl): per-axis
// products, xor-combined, one finalising multiply.
inline constexpr std::uint32_t kLatticeX = 0x8da6b343u;
inline constexpr std::uint32_t kLatticeY = 0xd8163841u;
inline constexpr std::uint32_t kLatticeZ = 0xcb1ab31fu;
constexpr std::uint32_t latticeFinish(std::uint32_t h) {
  h ^= h >> 16;
  return h * 0x7feb352du;
}
inline std::uint32_t latticeHash(glm::ivec3 c) {
  return latticeFinish((std::uint32_t(c.x) * kLatticeX) ^ (std::uint32_t(c.y) * kLatticeY) ^
                       (std::uint32_t(c.z) * kLatticeZ));
}
inline std::uint32_t latticeHash(glm::ivec2 c) {
  return latticeFinish((std::uint32_t(c.x) * kLatticeX) ^ (std::uint32_t(c.y) * kLatticeY));
}

// Top 24 bits, exact in a float, in [0, 1).
constexpr float hashToUnit(std::uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

}  // namespace openfab::gpu::reference
