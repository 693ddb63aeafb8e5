#pragma once

// Counts heap allocations made by the current thread, so a test can prove
// that a control tick allocates nothing. Every test binary links this
// counter (uvms_gtest links uvms_allocation_counter), and it counts each call
// of every allocation entry point: all forms of operator new and the C
// allocator (malloc, calloc, realloc, reallocarray, posix_memalign,
// aligned_alloc, memalign, valloc, pvalloc). The C allocator matters because
// Eigen allocates its dynamic-size matrices with std::malloc, so an
// accidental temporary (a missing .noalias(), an implicit resize) is only
// visible there.
//
// How it counts depends on who owns the heap:
// * glibc (release, debug, ci, cross builds): the counter interposes the C
//   allocator and operator new in the test binary; each replacement counts
//   and forwards to glibc's own allocator (the __libc_* entry points), so
//   glibc's free releases memory from either side.
// * AddressSanitizer or ThreadSanitizer (asan preset): the sanitizer owns
//   malloc and operator new, so nothing is replaced; the counter installs the
//   sanitizer's allocation hook (__sanitizer_install_malloc_and_free_hooks,
//   compiler-rt include/sanitizer/allocator_interface.h), which its allocator
//   calls for every allocation of either kind. There a realloc to size 0,
//   which only frees, is not counted.
// tests/support/allocation_counter_test.cpp proves each entry point is seen
// in the build under test.

#include <cstddef>

namespace uvms::testing {

/// Number of allocation calls made by this thread since it started.
std::size_t allocationCount() noexcept;

/// Allocation calls made by this thread between construction and `count()`.
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(allocationCount()) {}
  std::size_t count() const noexcept { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace uvms::testing
