// Micro patterns by arena slot: every thread of the arena reserved for
// gets its own set, the sets stay as many as the slots however many
// threads have called, and a slot not reserved is refused rather than
// sharing a set.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/tessellate/displaced_patches.h"

namespace openfab::tessellate {
namespace {

TEST(PatternsPerThread, EachSlotOfTheArenaHasItsOwnPatterns) {
  PatternsPerThread patterns;
  tbb::task_arena arena(2);
  arena.execute([&] {
    patterns.reserve();
    std::atomic<int> wrong{0};
    tbb::parallel_for(0, 64, [&](int i) {
      const std::uint32_t n = 1 + std::uint32_t(i % 5);
      const MicroTriangulation& p = patterns.local().pattern({n, n, 1});
      if (p.segments != std::array<std::uint32_t, 3>{n, n, 1}) ++wrong;
    });
    EXPECT_EQ(wrong.load(), 0);
  });
  const std::size_t held = patterns.bytes();
  EXPECT_GT(held, 0u);
  // Renders called from ever new threads (the Studio's pool) reuse the
  // arena's slots: nothing more is held.
  for (int k = 0; k < 4; ++k) {
    std::thread caller([&] {
      arena.execute([&] {
        patterns.reserve();
        for (std::uint32_t n = 1; n <= 5; ++n) patterns.local().pattern({n, n, 1});
      });
    });
    caller.join();
  }
  EXPECT_EQ(patterns.bytes(), held);
}

TEST(PatternsPerThread, ASlotNotReservedIsRefused) {
  // Sets are made only by reserve(), before an arena's threads tessellate:
  // a slot beyond them is refused rather than made while others read.
  PatternsPerThread patterns;
  tbb::task_arena arena(1);
  arena.execute([&] {
    EXPECT_THROW(patterns.local(), std::logic_error);
    patterns.reserve();
    EXPECT_EQ(patterns.local().pattern({3, 2, 2}).segments, (std::array<std::uint32_t, 3>{3, 2, 2}));
  });
}

}  // namespace
}  // namespace openfab::tessellate
