#pragma once

// UVMS_ASSERT(condition): a precondition check for the noexcept tick
// functions (sizes, indices), active in debug and sanitizer builds and
// compiled out with NDEBUG unless UVMS_ENABLE_ASSERTS is defined, as
// Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE and Drake's DRAKE_ASSERT are. A
// failed check prints the file, the line and the condition and aborts: in a
// tick there is no caller to throw to, and going on would corrupt memory.

#include <cstdio>
#include <cstdlib>

namespace uvms::detail {

[[noreturn]] inline void assertionFailed(const char* condition, const char* file,
                                         int line) noexcept {
  std::fprintf(stderr, "%s:%d: UVMS_ASSERT(%s) failed\n", file, line, condition);
  std::abort();
}

}  // namespace uvms::detail

#if !defined(NDEBUG) || defined(UVMS_ENABLE_ASSERTS)
#define UVMS_ASSERT(condition)        \
  ((condition) ? static_cast<void>(0) \
               : ::uvms::detail::assertionFailed(#condition, __FILE__, __LINE__))
#else
#define UVMS_ASSERT(condition) static_cast<void>(sizeof(condition))
#endif
