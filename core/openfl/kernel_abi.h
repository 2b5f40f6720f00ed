#pragma once
// The contract between generated kernels and the GPU runtime (core/gpu):
// descriptor bindings, push constants, and the word layout of every
// per-element record. It follows shaders/openfl/dispatch.glsl: workgroup
// size is specialization constant 0, push constants start with
// {uint base; uint count;}, per-element buffers are bound per chunk.
// docs/openfl.md describes it; reflection JSON repeats the per-fablet parts.
#include <cstdint>
#include <string>
#include <vector>

#include "core/openfl/ast.h"

namespace openfab::openfl::abi {

inline constexpr std::uint32_t kVersion = 2;
inline constexpr std::uint32_t kMaxMixtureEntries = 16;
inline constexpr std::uint32_t kLoopLimitConstantId = 1;  // 0 is the workgroup size
// Below 65535 on purpose: llvmpipe (lavapipe) silently ends any one loop
// after 65535 iterations, so a larger budget would never be reached there
// and a runaway loop would end unreported, with a wrong result.
inline constexpr std::uint32_t kDefaultLoopLimit = 1u << 15;

// Status flags, OR-ed into the status buffer's first word; the second
// word receives the smallest failing element (initialise it to ~0u).
inline constexpr std::uint32_t kStatusLoopBudgetExceeded = 1;

// Push constants: the dispatch header, then for volume kernels the slab
// origin and voxel size (std430 offsets).
inline constexpr std::uint32_t kSurfacePushBytes = 8;
inline constexpr std::uint32_t kVolumeOriginOffset = 16;
inline constexpr std::uint32_t kVolumeVoxelSizeOffset = 32;
inline constexpr std::uint32_t kVolumePushBytes = 48;

// Surface vertex records start with the SurfaceAttributes fields position,
// normal, uv, dPdu and dPdv (14 words).
inline constexpr std::size_t kSurfaceHeaderFields = 5;
// The most materials one voxel can get: materials reach a fablet only as
// Material uniforms, so their number, 1..16.
std::uint32_t mixtureCapacity(const FabletDecl& fablet);
// Volume output per voxel: one float amount per Material uniform, in
// declaration order (one word if there is none). The runtime knows the
// slot each uniform is bound to, so the kernel writes no slots and does
// not pack the present ones to the front: on lavapipe every word a lane
// stores is a scalar store of its own, and slots with amounts at computed
// positions took a quarter of the Marble kernel's instructions.
std::uint32_t compositionWords(const FabletDecl& fablet);

enum class BindingRole : std::uint8_t { Items, Output, Status, Nearest, Uniforms, Texels };

// How a kernel sees a binding's buffer: a uniform block, a storage buffer,
// or read-only uvec4 texels (a usamplerBuffer), which per-element inputs
// use because lavapipe reads texels for all lanes at once (core/gpu).
enum class BufferKind : std::uint8_t { Uniform, Storage, Texel };

struct Binding {
  BindingRole role;
  BufferKind kind;
  std::uint32_t elementWords; // per-element buffers: words per element; 0 = whole buffer
};

// "uniform", "storage", "texel": the kind as reflection names it.
std::string kindName(BufferKind kind);

// One field of a per-element record: 32-bit words from `offset`.
struct RecordField {
  std::string name;
  Type type;
  std::uint32_t offset;
};

struct RecordLayout {
  std::vector<RecordField> fields;
  std::uint32_t stride = 0;  // words per element
};

// Words per texel of a Texel binding; input records are whole texels.
inline constexpr std::uint32_t kTexelWords = 4;

// Input records (read as texels; stride padded to whole texels):
RecordLayout surfaceInputLayout(const PhaseDecl& surface);
// The nearest point and signed distance come first when the fablet calls
// distance(), then the @nearest varyings.
RecordLayout nearestLayout(const PhaseDecl& volume, bool usesDistance);
// Output records (storage buffers, packed):
RecordLayout surfaceOutputLayout(const PhaseDecl& surface);

// Binding i of descriptor set 0 is element i: dense, as core/gpu expects.
// The interval surface kernel reads [lo, hi] patch records (twice the
// vertex record) and writes 6 floats: displacement low xyz, high xyz.
std::vector<Binding> moduleBindings(const FabletDecl& fablet, Phase phase, bool interval = false);
inline constexpr std::uint32_t kIntervalOutputWords = 6;
// Index of `role` in `bindings`, or -1.
int bindingOf(const std::vector<Binding>& bindings, BindingRole role);
std::string roleName(BindingRole role);

}  // namespace openfab::openfl::abi
