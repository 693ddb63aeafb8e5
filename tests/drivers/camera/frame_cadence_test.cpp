#include "drivers/camera/frame_cadence.hpp"

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

CameraStatistics arrivals(std::initializer_list<double> times) {
  FrameCadence cadence(10.0);
  CameraStatistics statistics;
  for (const double t : times) {
    cadence.onFrame(t, statistics);
  }
  return statistics;
}

TEST(FrameCadence, FramesWithinHalfAPeriodOfTheirSlotAreOnTime) {
  const CameraStatistics s = arrivals({5.0, 5.1, 5.24, 5.3, 5.4});
  EXPECT_EQ(s.frames, 5u);
  EXPECT_EQ(s.late_frames, 0u);
  EXPECT_EQ(s.dropped_frames, 0u);
}

TEST(FrameCadence, AGapCountsOneLateFrameAndTheSlotsThatPassedEmpty) {
  // 0.16 s = 1.6 periods: late, one slot lost; 0.5 s: four slots lost.
  const CameraStatistics s = arrivals({0.0, 0.16, 0.66, 0.76});
  EXPECT_EQ(s.frames, 4u);
  EXPECT_EQ(s.late_frames, 2u);
  EXPECT_EQ(s.dropped_frames, 1u + 4u);
}

}  // namespace
}  // namespace uvms::drivers
