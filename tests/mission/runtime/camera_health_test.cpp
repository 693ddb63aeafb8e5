// CameraHealth: the camera's frame arrival as a Device named "camera".
// Time is the test's: a ManualClock and the newest frame's time, both set
// by hand, so every transition is at an exact instant.

#include "mission/runtime/camera_health.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace uvms::mission {
namespace {

using drivers::DeviceState;

struct Camera {
  ManualClock clock{10.0};
  double newest = -1.0;  ///< [s] the newest frame's time; negative: none yet
  CameraHealth health{0.5, clock, [this] { return newest; }};
};

TEST(CameraHealth, IsTheDeviceNamedCamera) {
  Camera c;
  EXPECT_STREQ(c.health.name(), "camera");
  EXPECT_DOUBLE_EQ(c.health.frameTimeout(), 0.5);
}

TEST(CameraHealth, StartsUntilTheFirstFrameIsOkWithinTheTimeoutAndFaultsAfter) {
  Camera c;
  drivers::DeviceHealth h = c.health.health();
  EXPECT_EQ(h.state, DeviceState::kStarting);
  EXPECT_STREQ(h.reason, "no camera frame yet");
  EXPECT_LT(h.last_feedback, 0.0);
  // Without a frame it stays starting, however long.
  c.clock.set(100.0);
  EXPECT_EQ(c.health.health().state, DeviceState::kStarting);

  c.newest = 100.0;
  h = c.health.health();
  EXPECT_EQ(h.state, DeviceState::kOk);
  EXPECT_DOUBLE_EQ(h.last_feedback, 100.0);
  c.clock.set(100.5);
  EXPECT_EQ(c.health.health().state, DeviceState::kOk) << "a frame exactly a timeout old";
  c.clock.set(100.51);
  h = c.health.health();
  EXPECT_EQ(h.state, DeviceState::kFault);
  EXPECT_STREQ(h.reason, "no camera frame within its timeout");
  EXPECT_DOUBLE_EQ(h.last_feedback, 100.0);
}

TEST(CameraHealth, IsOkAgainWhenFramesResume) {
  Camera c;
  c.newest = 10.0;
  c.clock.set(12.0);
  ASSERT_EQ(c.health.health().state, DeviceState::kFault);
  c.newest = 12.0;
  EXPECT_EQ(c.health.health().state, DeviceState::kOk) << "the monitor decides what a fault means";
}

TEST(CameraHealth, StartUpdateAndStopLeaveTheHealthToTheFrames) {
  Camera c;
  c.newest = 10.0;
  c.health.start(10.0);
  c.health.update(10.2);
  EXPECT_EQ(c.health.health().state, DeviceState::kOk);
  c.health.stop();
  EXPECT_EQ(c.health.health().state, DeviceState::kOk);
}

TEST(CameraHealth, SilentCountsFromTheLaterOfTheNewestFrameAndTheStart) {
  Camera c;
  // No frame at all: silent once a timeout has passed since `since`.
  EXPECT_FALSE(c.health.silent(10.0, 10.5));
  EXPECT_TRUE(c.health.silent(10.0, 10.51));
  EXPECT_NE(c.health.silenceReason(10.0, 10.51).find("camera: no frame within its timeout"),
            std::string::npos);
  EXPECT_NE(c.health.silenceReason(10.0, 10.51).find("since the localization started"),
            std::string::npos)
      << c.health.silenceReason(10.0, 10.51);
  // A frame from before `since` does not make the camera silent sooner.
  c.newest = 5.0;
  EXPECT_FALSE(c.health.silent(10.0, 10.4));
  // A frame after `since`: silent a timeout after it.
  c.newest = 10.3;
  EXPECT_FALSE(c.health.silent(10.0, 10.79));
  EXPECT_TRUE(c.health.silent(10.0, 10.81));
  EXPECT_NE(c.health.silenceReason(10.0, 10.81).find("the newest is 0.51"), std::string::npos)
      << c.health.silenceReason(10.0, 10.81);
}

TEST(CameraHealth, RejectsABadTimeoutOrNoFrameSource) {
  ManualClock clock;
  const auto none = [] { return -1.0; };
  EXPECT_THROW(CameraHealth(0.0, clock, none), std::invalid_argument);
  EXPECT_THROW(CameraHealth(std::nan(""), clock, none), std::invalid_argument);
  EXPECT_THROW(CameraHealth(1.0, clock, CameraHealth::NewestFrame{}), std::invalid_argument);
}

}  // namespace
}  // namespace uvms::mission
