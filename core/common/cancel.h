#pragma once
// A cancellation flag polled by long-running work between units of work
// (layers, slabs, files). Cheap to poll; safe to set from a signal handler.
#include <atomic>

#include "core/common/error.h"

namespace openfab {

class CancelToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return flag_.load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (cancelled()) throw CancelledError();
  }

 private:
  std::atomic<bool> flag_{false};
};

}  // namespace openfab
