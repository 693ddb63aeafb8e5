#pragma once

// UVMS_ASSERT(condition): the precondition check of the tick functions
// (sizes and indices of their arguments), in the manner of Drake's
// DRAKE_ASSERT and Pinocchio's PINOCCHIO_CHECK_ARGUMENT_SIZE.
//
// Active in debug and sanitizer builds (NDEBUG not defined) and wherever
// UVMS_ENABLE_ASSERTS is defined; compiled out otherwise (the release build
// the vehicle runs), where the condition is not evaluated. A failed check
// prints file, line, function and condition to stderr and aborts: a violated
// precondition is a programming error, which a noexcept tick could not
// report through its result anyway.

#include <cstdio>
#include <cstdlib>

namespace uvms::detail {

/// Reports a failed UVMS_ASSERT and aborts.
[[noreturn]] inline void assertionFailed(const char* condition, const char* file, int line,
                                         const char* function) noexcept {
  std::fprintf(stderr, "%s:%d: %s: UVMS_ASSERT(%s) failed\n", file, line, function, condition);
  std::abort();
}

}  // namespace uvms::detail

#if !defined(NDEBUG) || defined(UVMS_ENABLE_ASSERTS)
/// 1 where UVMS_ASSERT checks its condition, 0 where it is compiled out.
#define UVMS_ASSERTS_ENABLED 1
#define UVMS_ASSERT(condition)  \
  (static_cast<bool>(condition) \
       ? static_cast<void>(0)   \
       : ::uvms::detail::assertionFailed(#condition, __FILE__, __LINE__, __func__))
#else
#define UVMS_ASSERTS_ENABLED 0
// Unevaluated: the names in the condition still count as used.
#define UVMS_ASSERT(condition) static_cast<void>(sizeof(!(condition)))
#endif
