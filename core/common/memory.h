#pragma once
// Memory accounting. The engine sizes its slabs from a byte budget and
// records every large buffer it holds in a MemoryLedger, so that tests can
// check the budget holds without relying on the process's RSS.
#include <atomic>
#include <cstddef>

namespace openfab {

class MemoryLedger {
 public:
  void add(std::size_t bytes);
  void release(std::size_t bytes);
  std::size_t current() const { return current_.load(); }
  std::size_t peak() const { return peak_.load(); }

 private:
  std::atomic<std::size_t> current_{0};
  std::atomic<std::size_t> peak_{0};
};

// Peak resident set size of this process in bytes (VmHWM), 0 if unknown.
std::size_t peakResidentBytes();

// Hands the allocator's free pages back to the system (glibc's
// malloc_trim; nothing elsewhere). Freed memory inside the heap stays
// resident otherwise: after the 12-inch insect in amber's wings, whose
// micro geometry comes and goes in millions of small blocks over both
// threads' arenas, 26 MB of it.
void returnFreeMemory();

// Gives the pages wholly inside [begin, begin + bytes) back to the system
// (madvise on Linux; nothing elsewhere). They read as zero when touched
// again, so this is for buffers rewritten before they are read.
void releasePages(void* begin, std::size_t bytes);

}  // namespace openfab
