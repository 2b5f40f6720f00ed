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

}  // namespace openfab::gpu
