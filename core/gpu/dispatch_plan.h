#pragma once
// Splitting one logical 1D dispatch of N elements into chunks that respect
// the device limits: each chunk's slice of every per-element buffer stays
// within maxStorageBufferRange and starts at an aligned offset, and its
// workgroup count stays within maxComputeWorkGroupCount[0]. Pure
// arithmetic, tested with small fake limits.
#include <cstdint>
#include <span>
#include <vector>

namespace openfab::gpu {

struct DispatchLimits {
  std::uint64_t maxStorageBufferRange = 0;
  std::uint64_t storageOffsetAlignment = 1;
  std::uint32_t maxWorkGroupCountX = 0;
};

struct DispatchChunk {
  std::uint64_t first = 0;   // first element
  std::uint32_t count = 0;   // elements in this chunk
  std::uint32_t groups = 0;  // workgroups to dispatch along x
};

// `elementBytes` lists, for every buffer bound per element, the bytes one
// element occupies in it. Throws GpuError when one element cannot fit.
std::vector<DispatchChunk> planDispatch(std::uint64_t elementCount, std::uint32_t localSize,
                                        std::span<const std::uint32_t> elementBytes, const DispatchLimits& limits);

}  // namespace openfab::gpu
