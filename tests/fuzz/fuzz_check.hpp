#pragma once

// What a fuzz target asserts beyond "no crash": a broken invariant (a round
// trip that does not hold, counters that disagree) prints the condition and
// where, then aborts, so libFuzzer saves the input as a crash like any
// sanitizer report. Unlike UVMS_ASSERT it is never compiled out.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace uvms::fuzz {

template <std::size_t N>
bool allFinite(const std::array<double, N>& values) {
  for (const double v : values) {
    if (!std::isfinite(v)) {
      return false;
    }
  }
  return true;
}

[[noreturn]] inline void invariantFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace uvms::fuzz

#define UVMS_FUZZ_CHECK(condition)    \
  ((condition) ? static_cast<void>(0) \
               : ::uvms::fuzz::invariantFailed(#condition, __FILE__, __LINE__))
