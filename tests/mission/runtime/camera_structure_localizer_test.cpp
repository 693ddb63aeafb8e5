// CameraStructureLocalizer, the lock-step localizer over the simulator:
// the camera's health follows the simulated camera's exposures without
// rendering a frame, and a localization whose camera goes silent fails at
// once, naming the camera, instead of fitting on the frames it had. Time is
// the simulator's.

#include "mission/runtime/camera_structure_localizer.hpp"

#include <string>

#include <gtest/gtest.h>

#include "tests/mission/runtime/localizer_world.hpp"

namespace uvms::mission {
namespace {

using testing::bodyPose;
using testing::world;

/// The default scenario with the camera's link lost from `start` [s] on.
drivers::sim::Scenario cameraLostAt(double start) {
  drivers::sim::Scenario scenario = world().scenario;
  drivers::sim::Fault dropout;
  dropout.device = drivers::sim::SimDevice::kCamera;
  dropout.start = start;
  scenario.faults.push_back(dropout);
  return scenario;
}

/// The lock-step localizer on `sim`, wired as the simulator's world wires it.
CameraStructureLocalizer localizerOn(drivers::sim::Simulator& sim) {
  return CameraStructureLocalizer(
      world().localizer,
      [&sim](drivers::CameraFrame& frame) { return sim.camera().tryGrab(frame); },
      [&sim] { return sim.camera().newestExposure(); }, world().plant.camera_frame_timeout,
      sim.clock());
}

TEST(CameraStructureLocalizer, CameraHealthFollowsTheExposuresWithoutAGrab) {
  drivers::sim::Simulator sim(world().model, world().plant, cameraLostAt(2.05));
  const CameraStructureLocalizer localizer = localizerOn(sim);
  const double timeout = world().plant.camera_frame_timeout;
  EXPECT_STREQ(localizer.camera().name(), "camera");
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kOk) << "exposed at t = 0";
  sim.step(2.0 + timeout - 0.02);
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kOk);
  EXPECT_NEAR(localizer.camera().health().last_feedback, 2.0, 1e-9);
  sim.step(0.04);
  const drivers::DeviceHealth health = localizer.camera().health();
  EXPECT_EQ(health.state, drivers::DeviceState::kFault);
  EXPECT_STREQ(health.reason, "no camera frame within its timeout");
  drivers::CameraFrame frame;
  ASSERT_TRUE(sim.camera().tryGrab(frame)) << "nothing was grabbed: the newest exposure waits";
  EXPECT_NEAR(frame.stamp, 2.0, 1e-9);
}

TEST(CameraStructureLocalizer, ALocalizationWhoseCameraGoesSilentFailsNamingTheCamera) {
  const double dt = 1.0 / world().config.control_rate;
  const double timeout = world().plant.camera_frame_timeout;
  drivers::sim::Simulator sim(world().model, world().plant, cameraLostAt(0.95));
  CameraStructureLocalizer localizer = localizerOn(sim);
  localizer.start(sim.clock().now());
  StructureFix fix;
  Progress progress = Progress::kRunning;
  while (progress == Progress::kRunning && sim.clock().now() < 10.0) {
    sim.step(dt);
    ASSERT_TRUE(localizer.recordPose(sim.clock().now(), bodyPose(sim)));
    progress = localizer.poll(sim.clock().now(), fix);
  }
  ASSERT_EQ(progress, Progress::kFailed);
  EXPECT_EQ(fix.failure.rfind("camera: no frame within its timeout", 0), 0u) << fix.failure;
  EXPECT_GT(localizer.framesProcessed(), 5u) << "it had frames, and did not fit on them";
  EXPECT_EQ(localizer.fitsAttempted(), 0u);
  // At the first poll a timeout after the last frame (0.9 s).
  EXPECT_GE(sim.clock().now(), 0.9 + timeout - 1e-6);
  EXPECT_LT(sim.clock().now(), 0.9 + timeout + 2.0 * dt);
  EXPECT_EQ(localizer.camera().health().state, drivers::DeviceState::kFault);
}

TEST(CameraStructureLocalizer, ALocalizationStartedLongAfterTheLastFrameFailsATimeoutLater) {
  const double dt = 1.0 / world().config.control_rate;
  const double timeout = world().plant.camera_frame_timeout;
  drivers::sim::Simulator sim(world().model, world().plant, cameraLostAt(0.05));
  CameraStructureLocalizer localizer = localizerOn(sim);
  sim.step(5.0);
  const double start = sim.clock().now();
  localizer.start(start);
  StructureFix fix;
  EXPECT_EQ(localizer.poll(start, fix), Progress::kRunning);
  Progress progress = Progress::kRunning;
  while (progress == Progress::kRunning && sim.clock().now() < start + 10.0) {
    sim.step(dt);
    ASSERT_TRUE(localizer.recordPose(sim.clock().now(), bodyPose(sim)));
    progress = localizer.poll(sim.clock().now(), fix);
  }
  ASSERT_EQ(progress, Progress::kFailed);
  EXPECT_NE(fix.failure.find("since the localization started"), std::string::npos) << fix.failure;
  EXPECT_GE(sim.clock().now(), start + timeout - 1e-6);
  EXPECT_LT(sim.clock().now(), start + timeout + 2.0 * dt);
}

}  // namespace
}  // namespace uvms::mission
