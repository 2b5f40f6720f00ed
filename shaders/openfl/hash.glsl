// OpenFL standard library: integer hashes for noise lattices.
// Only 32-bit unsigned arithmetic, whose wrap-around is defined in both GLSL
// and C++, so the GPU and core/gpu/reference/hash.h agree bit for bit.
#ifndef OFL_HASH_GLSL
#define OFL_HASH_GLSL

// lowbias32 (Chris Wellons' hash-prospector): a strong, cheap finaliser.
uint ofl_hash(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Nested like Perlin's permutation lookups: well mixed in every bit, for
// general use (feature points, seeds). Noise uses the cheaper lattice hash.
uint ofl_hash(uvec2 v) { return ofl_hash(v.x + ofl_hash(v.y)); }
uint ofl_hash(uvec3 v) { return ofl_hash(v.x + ofl_hash(v.y + ofl_hash(v.z))); }
uint ofl_hash(ivec2 v) { return ofl_hash(uvec2(v)); }
uint ofl_hash(ivec3 v) { return ofl_hash(uvec3(v)); }

// Lattice hash for noise: one multiply per axis (so neighbouring cells
// reuse products: (x + 1) * P = x * P + P) and one finalising multiply per
// cell, against five multiplies of the nested ofl_hash(uvec3). Only the
// high bits are well mixed (a product's top bits depend on every input
// bit); noise takes its gradients and feature points from them.
const uint OFLP_LATTICE_X = 0x8da6b343u;
const uint OFLP_LATTICE_Y = 0xd8163841u;
const uint OFLP_LATTICE_Z = 0xcb1ab31fu;
uint ofl_lattice_finish(uint h) {
  h ^= h >> 16;
  return h * 0x7feb352du;
}
uint ofl_lattice_hash(ivec3 c) {
  uvec3 u = uvec3(c);
  return ofl_lattice_finish((u.x * OFLP_LATTICE_X) ^ (u.y * OFLP_LATTICE_Y) ^ (u.z * OFLP_LATTICE_Z));
}
uint ofl_lattice_hash(ivec2 c) {
  uvec2 u = uvec2(c);
  return ofl_lattice_finish((u.x * OFLP_LATTICE_X) ^ (u.y * OFLP_LATTICE_Y));
}

// Top 24 bits, so the result is exact in a float and never reaches 1.
float ofl_hash_to_unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

#endif
