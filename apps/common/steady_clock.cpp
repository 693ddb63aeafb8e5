#include "apps/common/steady_clock.hpp"

#include <cmath>

namespace uvms::apps {
namespace {

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

std::int64_t monotonicNanoseconds() noexcept {
  timespec ts{};
  // CLOCK_MONOTONIC cannot fail on Linux with a valid pointer.
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNanosecondsPerSecond + ts.tv_nsec;
}

}  // namespace

SteadyClock::SteadyClock() noexcept : epoch_ns_(monotonicNanoseconds()) {}

double SteadyClock::now() const noexcept {
  // The difference is taken in integer nanoseconds so that the double keeps
  // nanosecond resolution for 100+ days of mission, whatever the uptime.
  return static_cast<double>(monotonicNanoseconds() - epoch_ns_) * 1e-9;
}

timespec SteadyClock::monotonicAt(double t) const noexcept {
  const std::int64_t ns = epoch_ns_ + std::llround(t * 1e9);
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNanosecondsPerSecond);
  ts.tv_nsec = static_cast<long>(ns % kNanosecondsPerSecond);
  if (ts.tv_nsec < 0) {
    ts.tv_nsec += kNanosecondsPerSecond;
    ts.tv_sec -= 1;
  }
  return ts;
}

}  // namespace uvms::apps
