#include "core/gpu/dispatch_plan.h"

#include <limits>

#include <gtest/gtest.h>

#include "core/gpu/gpu_error.h"

namespace openfab::gpu {
namespace {

// Chunks must tile [0, n) exactly, in order.
void expectTiles(const std::vector<DispatchChunk>& chunks, std::uint64_t n, std::uint32_t localSize) {
  std::uint64_t next = 0;
  for (const DispatchChunk& c : chunks) {
    EXPECT_EQ(c.first, next);
    EXPECT_GT(c.count, 0u);
    EXPECT_EQ(c.groups, (c.count + localSize - 1) / localSize);
    next += c.count;
  }
  EXPECT_EQ(next, n);
}

TEST(DispatchPlan, FitsInOneChunkWhenSmall) {
  const ElementBuffer bytes[] = {{16}};
  auto chunks = planDispatch(1000, 64, bytes, {1u << 27, 16, 65535});
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0].groups, 16u);
  expectTiles(chunks, 1000, 64);
}

TEST(DispatchPlan, SplitsAtTheWorkgroupCountLimit) {
  auto chunks = planDispatch(10 * 64 + 5, 64, {}, {1u << 27, 16, 4});
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[0].groups, 4u);
  EXPECT_EQ(chunks[2].count, 2u * 64 + 5);
  expectTiles(chunks, 10 * 64 + 5, 64);
}

TEST(DispatchPlan, SplitsAtTheStorageRangeWithAlignedOffsets) {
  // 12-byte elements, 64-byte alignment: starts must be multiples of 16
  // elements, and of the 8-wide workgroup.
  const ElementBuffer bytes[] = {{12}, {4}};
  const DispatchLimits limits{1000, 64, 65535};
  auto chunks = planDispatch(500, 8, bytes, limits);
  expectTiles(chunks, 500, 8);
  for (const DispatchChunk& c : chunks) {
    EXPECT_EQ(c.first * 12 % 64, 0u);
    EXPECT_EQ(c.first * 4 % 64, 0u);
    EXPECT_LE(std::uint64_t(c.count) * 12, limits.maxStorageBufferRange);
  }
  EXPECT_EQ(chunks[0].count, 80u);  // 83 fit in 1000 bytes; 80 is the largest multiple of 16
}

TEST(DispatchPlan, TexelBuffersFollowTheTexelLimits) {
  // A 32-byte record bound as texels (at most 512 bytes per view, offsets
  // aligned to 256) beside a 4-byte storage record (1000 bytes, 16).
  const ElementBuffer buffers[] = {{32, true}, {4}};
  DispatchLimits limits{1000, 16, 65535};
  limits.maxTexelBufferBytes = 512;
  limits.texelOffsetAlignment = 256;
  auto chunks = planDispatch(100, 4, buffers, limits);
  expectTiles(chunks, 100, 4);
  for (const DispatchChunk& c : chunks) {
    EXPECT_EQ(c.first * 32 % 256, 0u);
    EXPECT_LE(std::uint64_t(c.count) * 32, 512u);
  }
  EXPECT_EQ(chunks[0].count, 16u);  // the texel view's range, not the storage range (250)
}

TEST(DispatchPlan, EmptyDispatchHasNoChunks) { EXPECT_TRUE(planDispatch(0, 64, {}, {1u << 27, 16, 65535}).empty()); }

TEST(DispatchPlan, RejectsElementsThatCannotFit) {
  const ElementBuffer bytes[] = {{4096}};
  EXPECT_THROW(planDispatch(10, 64, bytes, {1u << 16, 16, 65535}), GpuError);
}

// lavapipe compiles a kernel again for each value of bits 8-15 of a texel
// view's size, so views span whole granules wherever the buffer has room.
TEST(DispatchPlan, TexelViewsSpanWholeGranules) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  for (std::uint32_t count : {1u, 1000u, 4096u, 60842u, 262144u, 300000u}) {
    const std::uint64_t bytes = texelViewBytes(count, 16, std::uint64_t(count) * 16 + kTexelViewGranule, max);
    EXPECT_EQ(bytes % kTexelViewGranule, 0u) << count;
    EXPECT_GE(bytes, std::uint64_t(count) * 16) << count;
    EXPECT_LT(bytes, std::uint64_t(count) * 16 + kTexelViewGranule) << count;
  }
  EXPECT_EQ(texelViewBytes(1000, 32, 1u << 20, max), kTexelViewGranule);
}

TEST(DispatchPlan, TexelViewsStayExactWhereAGranuleDoesNotFit) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  // Past the buffer's memory, or past the device's texel view limit.
  EXPECT_EQ(texelViewBytes(1000, 16, 16000, max), 16000u);
  EXPECT_EQ(texelViewBytes(1000, 16, kTexelViewGranule - 16, max), 16000u);
  EXPECT_EQ(texelViewBytes(1000, 16, 1u << 20, 32768), 16000u);
}

}  // namespace
}  // namespace openfab::gpu
