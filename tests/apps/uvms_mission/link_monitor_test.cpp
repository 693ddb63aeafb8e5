// LinkMonitor: the feedback gaps of each link as the control tick sees
// them, and "late" as a gap beyond twice the link's own median.

#include "apps/uvms_mission/link_monitor.hpp"

#include <gtest/gtest.h>

namespace uvms::apps {
namespace {

/// A device whose last-feedback time the test sets.
class FeedbackDevice final : public drivers::Device {
 public:
  const char* name() const noexcept override { return "fake"; }
  void start(double) override {}
  void update(double) noexcept override {}
  void stop() noexcept override {}
  drivers::DeviceHealth health() const noexcept override {
    return {drivers::DeviceState::kOk, last_feedback, ""};
  }
  double last_feedback = -1.0;
};

TEST(LinkMonitor, CountsGapsBeyondTwiceTheMedianAsLate) {
  FeedbackDevice device;
  std::uint64_t samples = 0;
  LinkMonitor monitor({{"fast", &device, nullptr}, {"slow", nullptr, &samples}});
  // 10 ms ticks. The device delivers every tick, except two outages of 30
  // and 50 ms; the counter every 100 ms (10 ticks), once after 300 ms.
  double t = 0.0;
  int next_slow = 10;
  for (int tick = 1; tick <= 1000; ++tick) {
    t = 0.01 * tick;
    const bool outage = (tick > 300 && tick < 303) || (tick > 600 && tick < 605);
    if (!outage) {
      device.last_feedback = t;
    }
    if (tick == next_slow) {
      ++samples;
      next_slow += tick == 500 ? 30 : 10;
    }
    monitor.afterControlTick(t);
  }
  LinkRecord fast, slow;
  monitor.fill(0, fast);
  monitor.fill(1, slow);
  EXPECT_EQ(fast.feedback_updates, 1000 - 2 - 4);
  EXPECT_NEAR(fast.median_gap, 0.01, 1e-9);
  EXPECT_EQ(fast.late, 2);  // the 30 and 50 ms gaps
  EXPECT_NEAR(fast.max_gap, 0.05, 1e-9);
  EXPECT_NEAR(slow.median_gap, 0.1, 1e-9);
  EXPECT_EQ(slow.late, 1);  // the 300 ms gap
  EXPECT_NEAR(slow.max_gap, 0.3, 1e-9);
}

TEST(LinkMonitor, ALinkThatNeverDeliveredHasNoGaps) {
  FeedbackDevice device;
  LinkMonitor monitor({{"silent", &device, nullptr}});
  for (int tick = 1; tick <= 100; ++tick) {
    monitor.afterControlTick(0.01 * tick);
  }
  LinkRecord record;
  monitor.fill(0, record);
  EXPECT_EQ(record.feedback_updates, 0);
  EXPECT_EQ(record.late, 0);
  EXPECT_EQ(record.max_gap, 0.0);
}

TEST(LinkMonitor, RefusesASourceWithoutExactlyOneFeed) {
  FeedbackDevice device;
  std::uint64_t samples = 0;
  EXPECT_THROW(LinkMonitor({{"both", &device, &samples}}), std::invalid_argument);
  EXPECT_THROW(LinkMonitor({{"none", nullptr, nullptr}}), std::invalid_argument);
}

}  // namespace
}  // namespace uvms::apps
