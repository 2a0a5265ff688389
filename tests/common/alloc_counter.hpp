// Heap-allocation counter for real-time tests.
//
// Linking `rpc_test_alloc_counter` into a test executable interposes malloc,
// calloc, realloc, free (glibc's __libc_* are called underneath) and the global
// operator new/delete. While an `AllocGuard` is alive on a thread, every
// allocation made by that thread is counted. A control-loop tick that is
// claimed to be allocation-free is wrapped in a guard and the test asserts
// `guard.count() == 0`.
//
// Real-time safety: the counter itself never allocates; it is a thread_local
// integer and flag.
#pragma once

#include <cstddef>

namespace rpc::test {

/// Counts heap allocations made by the current thread while in scope.
class AllocGuard {
 public:
  AllocGuard();
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;

  /// Allocations (malloc/calloc/realloc/new) seen since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
  bool was_active_;
};

/// Total allocations counted on this thread while any guard was active.
std::size_t counted_allocations();

}  // namespace rpc::test
