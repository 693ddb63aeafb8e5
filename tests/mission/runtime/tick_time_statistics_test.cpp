// Median, 99th percentile and maximum of the per-tick CPU times, and the
// recording itself allocation-free.

#include "mission/runtime/tick_time_statistics.hpp"

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms::mission {
namespace {

TEST(TickTimeStatistics, OrderStatisticsOfTheRecordedTicks) {
  TickTimeStatistics stats(1000);
  // 1..1000 microseconds, recorded out of order.
  for (int i = 0; i < 1000; ++i) {
    stats.record(((i * 7919) % 1000 + 1) * 1e-6);
  }
  const TickTimeSummary summary = stats.summarize();
  EXPECT_EQ(summary.ticks, 1000U);
  EXPECT_DOUBLE_EQ(summary.median, 500e-6);  // nearest rank: the 500th of 1000
  EXPECT_DOUBLE_EQ(summary.p99, 990e-6);
  EXPECT_DOUBLE_EQ(summary.max, 1000e-6);
}

TEST(TickTimeStatistics, TicksBeyondTheCapacityStillCountTowardsTheMaximum) {
  TickTimeStatistics stats(2);
  stats.record(1.0);
  stats.record(2.0);
  stats.record(9.0);
  const TickTimeSummary summary = stats.summarize();
  EXPECT_EQ(summary.ticks, 3U);
  EXPECT_DOUBLE_EQ(summary.max, 9.0);
  EXPECT_DOUBLE_EQ(summary.median, 1.0);
}

TEST(TickTimeStatistics, EmptyRunsSummarizeToZero) {
  const TickTimeSummary summary = TickTimeStatistics(10).summarize();
  EXPECT_EQ(summary.ticks, 0U);
  EXPECT_EQ(summary.median, 0.0);
  EXPECT_EQ(summary.max, 0.0);
}

TEST(TickTimeStatistics, RecordingAllocatesNothing) {
  TickTimeStatistics stats(500);
  uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 600; ++i) {
    stats.record(i * 1e-6);
  }
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace uvms::mission
