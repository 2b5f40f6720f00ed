// OpenFL standard library: filtered texture sampling.
// Textures are mip pyramids of RGBA8 texels packed one per uint in a single
// buffer (layout in shaders/README.md), bound as a uniform texel buffer of
// uvec4 (four packed texels each). A buffer rather than sampled images
// because the engine can stream textures without image layouts, and the
// same filtering code then runs bit-for-bit like
// core/gpu/reference/texture.h; a texel buffer rather than a storage buffer
// because lavapipe, our CI device, fetches texels for all lanes in vector
// code but reads storage buffers one lane at a time.
// The includer defines OFL_TEXTURE_BINDING (and optionally OFL_TEXTURE_SET).
#ifndef OFL_TEXTURE_GLSL
#define OFL_TEXTURE_GLSL

#ifndef OFL_TEXTURE_SET
#define OFL_TEXTURE_SET 0
#endif

layout(set = OFL_TEXTURE_SET, binding = OFL_TEXTURE_BINDING) uniform usamplerBuffer ofl_texels;

// Packed texel i of the buffer.
uint oflp_texel_word(uint i) { return texelFetch(ofl_texels, int(i >> 2))[i & 3u]; }

const uint OFL_WRAP_REPEAT = 0u;
const uint OFL_WRAP_CLAMP = 1u;

struct OflTexture2D {
  uint base;
  uint width;
  uint height;
  uint levels;
  uint wrap;
};

struct OflTexture3D {
  uint base;
  uint width;
  uint height;
  uint depth;
  uint levels;
  uint wrap;
};

// Wraps texel index i into [0, n). Integer % is undefined for negative
// operands in GLSL, so repeat uses floor division in float (exact for any
// texture that fits a storage buffer).
int oflp_wrap(int i, int n, uint mode) {
  if (mode == OFL_WRAP_REPEAT) i -= n * int(floor(float(i) / float(n)));
  return clamp(i, 0, n - 1);
}

uint oflp_level_size(uint size, uint level) { return max(1u, size >> level); }

vec4 ofl_texel(OflTexture2D t, ivec2 texel, uint level) {
  uint l = min(level, t.levels - 1u);
  uint offset = t.base;
  for (uint i = 0u; i < l; ++i) offset += oflp_level_size(t.width, i) * oflp_level_size(t.height, i);
  int w = int(oflp_level_size(t.width, l));
  int h = int(oflp_level_size(t.height, l));
  int x = oflp_wrap(texel.x, w, t.wrap);
  int y = oflp_wrap(texel.y, h, t.wrap);
  return unpackUnorm4x8(oflp_texel_word(offset + uint(y * w + x)));
}

vec4 ofl_texture_bilinear(OflTexture2D t, vec2 uv, uint level) {
  uint l = min(level, t.levels - 1u);
  vec2 size = vec2(oflp_level_size(t.width, l), oflp_level_size(t.height, l));
  vec2 st = uv * size - 0.5;
  vec2 cell = floor(st);
  vec2 f = st - cell;
  ivec2 c = ivec2(cell);
  vec4 bottom = mix(ofl_texel(t, c, l), ofl_texel(t, c + ivec2(1, 0), l), f.x);
  vec4 top = mix(ofl_texel(t, c + ivec2(0, 1), l), ofl_texel(t, c + ivec2(1, 1), l), f.x);
  return mix(bottom, top, f.y);
}

vec4 ofl_texture_lod(OflTexture2D t, vec2 uv, float lod) {
  float clamped = clamp(lod, 0.0, float(t.levels - 1u));
  float l0 = floor(clamped);
  vec4 a = ofl_texture_bilinear(t, uv, uint(l0));
  if (clamped == l0) return a;
  return mix(a, ofl_texture_bilinear(t, uv, uint(l0) + 1u), clamped - l0);
}

// The footprint is the longer screen-axis derivative measured in level-0
// texels (as in GPU hardware), so a footprint of 2^k texels picks level k.
float ofl_texture_lod_from_derivatives(OflTexture2D t, vec2 duvdx, vec2 duvdy) {
  vec2 size = vec2(t.width, t.height);
  float footprint = max(length(duvdx * size), length(duvdy * size));
  return footprint > 1.0 ? log2(footprint) : 0.0;
}

vec4 ofl_texture_trilinear(OflTexture2D t, vec2 uv, vec2 duvdx, vec2 duvdy) {
  return ofl_texture_lod(t, uv, ofl_texture_lod_from_derivatives(t, duvdx, duvdy));
}

vec4 ofl_texel(OflTexture3D t, ivec3 texel, uint level) {
  uint l = min(level, t.levels - 1u);
  uint offset = t.base;
  for (uint i = 0u; i < l; ++i)
    offset += oflp_level_size(t.width, i) * oflp_level_size(t.height, i) * oflp_level_size(t.depth, i);
  int w = int(oflp_level_size(t.width, l));
  int h = int(oflp_level_size(t.height, l));
  int d = int(oflp_level_size(t.depth, l));
  int x = oflp_wrap(texel.x, w, t.wrap);
  int y = oflp_wrap(texel.y, h, t.wrap);
  int z = oflp_wrap(texel.z, d, t.wrap);
  return unpackUnorm4x8(oflp_texel_word(offset + uint((z * h + y) * w + x)));
}

vec4 ofl_texture_trilinear(OflTexture3D t, vec3 uvw, uint level) {
  uint l = min(level, t.levels - 1u);
  vec3 size = vec3(oflp_level_size(t.width, l), oflp_level_size(t.height, l), oflp_level_size(t.depth, l));
  vec3 st = uvw * size - 0.5;
  vec3 cell = floor(st);
  vec3 f = st - cell;
  ivec3 c = ivec3(cell);
  vec4 plane[2];
  for (int z = 0; z < 2; ++z) {
    vec4 bottom = mix(ofl_texel(t, c + ivec3(0, 0, z), l), ofl_texel(t, c + ivec3(1, 0, z), l), f.x);
    vec4 top = mix(ofl_texel(t, c + ivec3(0, 1, z), l), ofl_texel(t, c + ivec3(1, 1, z), l), f.x);
    plane[z] = mix(bottom, top, f.y);
  }
  return mix(plane[0], plane[1], f.z);
}

// A 2D texture's Min and Max pyramids (same layout as the texture, built
// with PyramidFilter::Min / Max), for the interval surface phase.
struct OflTextureBounds2D {
  uint minBase;
  uint maxBase;
  uint width;
  uint height;
  uint levels;
  uint wrap;
};

const float OFLP_MAX_BOUNDS_UV = 65536.0;  // beyond, texel indices could overflow

// Level-L block of level-l texel i, `shift` = L - l levels coarser.
int oflp_block(int i, int shift, int sizeL) { return min(i >> shift, sizeL - 1); }

// Level-L block intervals (up to two, returned count) holding the level-l
// texels [a, b] (unwrapped) along an axis of level-0 size size0. Level-l
// texel i lies in block min(i >> (L - l), size_L - 1), and a mip texel lies
// within its Min/Max block's bounds.
int oflp_block_spans(int a, int b, uint size0, uint l, uint L, uint wrap, out ivec2 s0, out ivec2 s1) {
  int sl = int(oflp_level_size(size0, l));
  int sL = int(oflp_level_size(size0, L));
  int shift = int(L - l);
  s1 = ivec2(0);
  if (wrap == OFL_WRAP_CLAMP) {
    s0 = ivec2(oflp_block(clamp(a, 0, sl - 1), shift, sL), oflp_block(clamp(b, 0, sl - 1), shift, sL));
    return 1;
  }
  if (b - a + 1 >= sl) {
    s0 = ivec2(0, sL - 1);
    return 1;
  }
  int wa = oflp_wrap(a, sl, wrap);
  int wb = oflp_wrap(b, sl, wrap);
  if (wa <= wb) {
    s0 = ivec2(oflp_block(wa, shift, sL), oflp_block(wb, shift, sL));
    return 1;
  }
  s0 = ivec2(oflp_block(wa, shift, sL), sL - 1);
  s1 = ivec2(0, oflp_block(wb, shift, sL));
  return 2;
}

// Per-channel bounds of every value ofl_texture_bilinear / _lod /
// _trilinear of the texture can return for uv in [uvLo, uvHi] at a level of
// detail <= maxLod. Boxes too wild to scan get [0, 1], which always holds.
void ofl_texture_bounds(OflTextureBounds2D t, vec2 uvLo, vec2 uvHi, float maxLod, out vec4 lo, out vec4 hi) {
  lo = vec4(0.0);
  hi = vec4(1.0);
  float reach = max(max(abs(uvLo.x), abs(uvLo.y)), max(abs(uvHi.x), abs(uvHi.y)));
  if (isnan(reach + maxLod) || isinf(reach + maxLod) || reach > OFLP_MAX_BOUNDS_UV || uvLo.x > uvHi.x ||
      uvLo.y > uvHi.y)
    return;
  // Scan at a level L whose texels are as wide as the box (a handful of
  // reads) and no finer than any level a sample may read.
  vec2 extent = (uvHi - uvLo) * vec2(t.width, t.height);
  float boxLevel = ceil(log2(max(max(extent.x, extent.y), 1.0)));
  uint L = uint(clamp(max(boxLevel, ceil(maxLod)), 0.0, float(t.levels - 1u)));
  OflTexture2D minimum = OflTexture2D(t.minBase, t.width, t.height, t.levels, t.wrap);
  OflTexture2D maximum = OflTexture2D(t.maxBase, t.width, t.height, t.levels, t.wrap);
  lo = vec4(1.0);
  hi = vec4(0.0);
  for (uint l = 0u; l <= L; ++l) {
    vec2 size = vec2(oflp_level_size(t.width, l), oflp_level_size(t.height, l));
    ivec2 a = ivec2(floor(uvLo * size - 0.5));
    ivec2 b = ivec2(floor(uvHi * size - 0.5)) + 1;
    ivec2 xs[2];
    ivec2 ys[2];
    int nx = oflp_block_spans(a.x, b.x, t.width, l, L, t.wrap, xs[0], xs[1]);
    int ny = oflp_block_spans(a.y, b.y, t.height, l, L, t.wrap, ys[0], ys[1]);
    for (int ix = 0; ix < nx; ++ix)
      for (int iy = 0; iy < ny; ++iy)
        for (int y = ys[iy].x; y <= ys[iy].y; ++y)
          for (int x = xs[ix].x; x <= xs[ix].y; ++x) {
            lo = min(lo, ofl_texel(minimum, ivec2(x, y), L));
            hi = max(hi, ofl_texel(maximum, ivec2(x, y), L));
          }
  }
}

#endif
