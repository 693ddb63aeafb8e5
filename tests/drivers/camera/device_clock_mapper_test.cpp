#include "drivers/camera/device_clock_mapper.hpp"

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

// The camera's clock reads 1000 s when ours reads 20 s; every frame takes
// 5 ms to arrive plus a jitter of up to 20 ms.
constexpr double kOffset = 20.0 - 1000.0;
constexpr double kMinDelay = 0.005;
constexpr double kJitter[] = {0.0, 0.02, 0.011, 0.0, 0.017, 0.003, 0.0, 0.019};

TEST(DeviceClockMapper, TakesTheFastestFramesOffsetAndDropsTheJitter) {
  DeviceClockMapper mapper(1e-4);
  for (int k = 0; k < 8; ++k) {
    const double device = 1000.0 + 0.1 * k;
    const double arrival = device + kOffset + kMinDelay + kJitter[k];
    const double stamp = mapper.map(device, arrival);
    // The first frame arrived with no jitter: from it on, every stamp is the
    // device time on our clock plus the minimum delay, within the drift
    // allowance of 1e-4 s/s over 0.7 s.
    EXPECT_NEAR(stamp, device + kOffset + kMinDelay, 1e-4 * 0.7) << k;
  }
}

TEST(DeviceClockMapper, FollowsACameraClockRunningSlow) {
  // The camera's clock runs 50 ppm slow: our offset grows 50 us per second.
  DeviceClockMapper mapper(1e-4);
  double stamp = 0.0;
  double arrival = 0.0;
  for (int k = 0; k <= 600; ++k) {  // 60 s at 10 Hz
    const double ours = 20.0 + 0.1 * k;
    const double device = 1000.0 + 0.1 * k * (1.0 - 50e-6);
    arrival = ours + kMinDelay + kJitter[k % 8];
    stamp = mapper.map(device, arrival);
  }
  // Stuck at the first offset it would be 3 ms early.
  EXPECT_NEAR(stamp, 20.0 + 60.0 + kMinDelay, 1e-4);
}

TEST(DeviceClockMapper, RestartsWhenTheCameraClockStepsBack) {
  DeviceClockMapper mapper(1e-4);
  EXPECT_DOUBLE_EQ(mapper.map(1000.0, 20.0), 20.0);
  // Camera reset: its clock starts again from 0 while ours runs on.
  EXPECT_DOUBLE_EQ(mapper.map(0.0, 25.0), 25.0);
  EXPECT_NEAR(mapper.map(0.1, 25.2), 25.1, 1e-4 * 0.1);  // 0.1 s of jitter removed
}

}  // namespace
}  // namespace uvms::drivers
