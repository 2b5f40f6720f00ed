#pragma once
// Splitting one logical 1D dispatch of N elements into chunks that respect
// the device limits: each chunk's slice of every per-element buffer stays
// within the range its descriptor allows and starts at an aligned offset,
// and its workgroup count stays within maxComputeWorkGroupCount[0]. Pure
// arithmetic, tested with small fake limits.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace openfab::gpu {

struct DispatchLimits {
  std::uint64_t maxStorageBufferRange = 0;
  std::uint64_t storageOffsetAlignment = 1;
  std::uint32_t maxWorkGroupCountX = 0;
  // Texel buffer views (uvec4 texels): maxTexelBufferElements * 16 bytes.
  std::uint64_t maxTexelBufferBytes = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t texelOffsetAlignment = 1;
};

// A buffer bound per element: the bytes one element occupies in it, and
// whether it is bound as a texel buffer view rather than a storage buffer.
struct ElementBuffer {
  std::uint32_t bytes = 0;
  bool texels = false;
};

struct DispatchChunk {
  std::uint64_t first = 0;   // first element
  std::uint32_t count = 0;   // elements in this chunk
  std::uint32_t groups = 0;  // workgroups to dispatch along x
};

// Throws GpuError when one element cannot fit.
std::vector<DispatchChunk> planDispatch(std::uint64_t elementCount, std::uint32_t localSize,
                                        std::span<const ElementBuffer> buffers, const DispatchLimits& limits);

// A chunk's texel view spans whole granules of this many bytes, past its
// elements where the buffer has room (Device::createBuffer leaves a
// granule after every buffer). Mesa 22.3's llvmpipe (lavapipe) keys its
// compiled shader variants on a flag it reads from bits 8-15 of a texel
// view's byte size (a texture field in a union with the buffer view's
// size), so chunks of different sizes each compiled the same kernel
// again: about 145 ms of LLVM on a 2-core EPYC, at the first slice of a
// render and after every fablet edit in Studio. A view of whole granules
// has those bits zero whatever its chunk's size. The kernel reads only
// its chunk's elements, so the wider view changes no result.
inline constexpr std::uint64_t kTexelViewGranule = 65536;

// The bytes a texel view of `elementBytes` * `count` bytes spans: rounded
// up to whole granules, unless that passes `room` (from the view's offset
// to the end of the buffer's memory) or `maxTexelBufferBytes`.
std::uint64_t texelViewBytes(std::uint32_t count, std::uint32_t elementBytes, std::uint64_t room,
                             std::uint64_t maxTexelBufferBytes);

}  // namespace openfab::gpu
