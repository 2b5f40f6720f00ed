#include "core/gpu/dispatch_plan.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "core/gpu/gpu_error.h"

namespace openfab::gpu {

std::vector<DispatchChunk> planDispatch(std::uint64_t elementCount, std::uint32_t localSize,
                                        std::span<const ElementBuffer> buffers, const DispatchLimits& limits) {
  if (localSize == 0 || limits.maxWorkGroupCountX == 0) throw GpuError("dispatch needs a workgroup size and count");
  // Chunk starts must be multiples of `step` elements: whole workgroups, and
  // byte offsets aligned for every per-element buffer.
  std::uint64_t step = localSize;
  std::uint64_t cap = std::uint64_t(limits.maxWorkGroupCountX) * localSize;
  cap = std::min<std::uint64_t>(cap, std::numeric_limits<std::uint32_t>::max());
  for (const ElementBuffer& b : buffers) {
    if (b.bytes == 0) continue;
    std::uint64_t align = std::max<std::uint64_t>(1, b.texels ? limits.texelOffsetAlignment : limits.storageOffsetAlignment);
    step = std::lcm(step, align / std::gcd(align, std::uint64_t(b.bytes)));
    cap = std::min(cap, (b.texels ? limits.maxTexelBufferBytes : limits.maxStorageBufferRange) / b.bytes);
  }
  std::uint64_t chunk = cap / step * step;
  if (chunk == 0)
    throw GpuError("dispatch cannot be chunked: " + std::to_string(step) +
                   " elements (one aligned workgroup) exceed the device's buffer range limits");
  std::vector<DispatchChunk> chunks;
  for (std::uint64_t first = 0; first < elementCount; first += chunk) {
    std::uint32_t count = std::uint32_t(std::min(chunk, elementCount - first));
    chunks.push_back({first, count, std::uint32_t((std::uint64_t(count) + localSize - 1) / localSize)});
  }
  return chunks;
}

std::uint64_t texelViewBytes(std::uint32_t count, std::uint32_t elementBytes, std::uint64_t room,
                             std::uint64_t maxTexelBufferBytes) {
  const std::uint64_t exact = std::uint64_t(count) * elementBytes;
  const std::uint64_t whole = (exact + kTexelViewGranule - 1) / kTexelViewGranule * kTexelViewGranule;
  return whole <= room && whole <= maxTexelBufferBytes ? whole : exact;
}

}  // namespace openfab::gpu
