#include "apps/common/steady_clock.hpp"

#include <cstdint>
#include <ctime>

#include <gtest/gtest.h>

namespace uvms::apps {
namespace {

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::int64_t toNs(const timespec& ts) {
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

TEST(SteadyClock, CountsClockMonotonicFromConstruction) {
  const std::int64_t before = monotonicNs();
  const SteadyClock clock;
  const std::int64_t after = monotonicNs();
  const std::int64_t read_before = monotonicNs();
  const double t = clock.now();
  const std::int64_t read_after = monotonicNs();
  // The epoch lies in [before, after] and the reading in [read_before, read_after].
  EXPECT_GE(t, static_cast<double>(read_before - after) * 1e-9 - 1e-9);
  EXPECT_LE(t, static_cast<double>(read_after - before) * 1e-9 + 1e-9);
  EXPECT_GE(t, 0.0);
}

TEST(SteadyClock, NeverGoesBackwards) {
  const SteadyClock clock;
  double last = clock.now();
  for (int i = 0; i < 10000; ++i) {
    const double t = clock.now();
    ASSERT_GE(t, last);
    last = t;
  }
}

TEST(SteadyClock, MapsItsTimesBackToClockMonotonic) {
  const std::int64_t before = monotonicNs();
  const SteadyClock clock;
  const std::int64_t after = monotonicNs();
  const std::int64_t epoch = toNs(clock.monotonicAt(0.0));
  EXPECT_GE(epoch, before);
  EXPECT_LE(epoch, after);
  EXPECT_EQ(toNs(clock.monotonicAt(1.5)) - epoch, 1'500'000'000);
  EXPECT_EQ(toNs(clock.monotonicAt(2.75e-7)) - epoch, 275);
  // A time before the epoch still gives a normalized timespec.
  const timespec earlier = clock.monotonicAt(-0.25);
  EXPECT_GE(earlier.tv_nsec, 0);
  EXPECT_LT(earlier.tv_nsec, 1'000'000'000);
  EXPECT_EQ(epoch - toNs(earlier), 250'000'000);
}

}  // namespace
}  // namespace uvms::apps
