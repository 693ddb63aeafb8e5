// The robot facade over the control pipeline: names resolve to handles or
// to nothing, refused commands come back with their reason, and each
// command reaches its stage (the vehicle-velocity feed-forward reaches task
// 4 and moves the vehicle); devices resolve by their name or a joint they
// drive, a latched fault is listed, refuses the arm's trajectories and is
// cleared only once the device reports ok.

#include "mission/runtime/vehicle_runtime.hpp"

#include <gtest/gtest.h>

#include "mission/runtime/camera_health.hpp"
#include "tests/mission/runtime/scripted_devices.hpp"

namespace uvms::mission {
namespace {

class NoLocalizer final : public StructureLocalizer {
 public:
  bool recordPose(double, const Eigen::Isometry3d&) noexcept override {
    ++poses;
    return true;
  }
  void start(double) override {}
  Progress poll(double, StructureFix& fix) override {
    fix.failure = "no camera in this test";
    return Progress::kFailed;
  }
  const drivers::Device& camera() const noexcept override { return camera_; }
  int poses = 0;

 private:
  ManualClock clock_;
  CameraHealth camera_{1.0, clock_, [] { return -1.0; }};
};

struct Runtime : ::testing::Test {
  testing::ScriptedVehicle vehicle;
  NoLocalizer localizer;
  VehicleRuntime runtime{
      loadRuntimeConfig(ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml")),
      vehicle.devices(), localizer};
  double now = 0.0;

  void SetUp() override {
    vehicle.navigation.sample_.position << 10.0, 5.0, 8.0;
    runtime.startDevices(now);
    runtime.start(now);
  }
  void tick(int ticks = 1) {
    for (int i = 0; i < ticks; ++i) {
      now += runtime.controlPeriod();
      runtime.controlTick(now);
    }
  }
  TaskId task(const char* name) {
    const std::optional<TaskId> id = runtime.findTask(name);
    EXPECT_TRUE(id.has_value()) << name;
    return id.value_or(TaskId{});
  }
};

TEST_F(Runtime, NamesResolveToHandlesOrToNothing) {
  EXPECT_FALSE(runtime.findTask("nope").has_value());
  EXPECT_FALSE(runtime.findController("nope").has_value());
  EXPECT_FALSE(runtime.findArm("nope").has_value());
  const std::optional<ArmId> bravo = runtime.findArm("bravo");
  ASSERT_TRUE(bravo.has_value());
  EXPECT_TRUE(runtime.findTrajectory(*bravo, "bravo_unfold").has_value());
  // A trajectory of the other arm is not the Bravo's.
  EXPECT_FALSE(runtime.findTrajectory(*bravo, "eca_fold").has_value());
  EXPECT_TRUE(runtime.findTask("auv_velocity").has_value());
}

// The attachment test pushes the vehicle backwards with task 4's
// feed-forward: with the vehicle free, the surge command must follow it.
TEST_F(Runtime, TheVelocityFeedForwardReachesTheVehicle) {
  const TaskId position = task("auv_position");
  const TaskId velocity = task("auv_velocity");
  ASSERT_TRUE(runtime.setTaskEnabled(position, false));
  ASSERT_TRUE(runtime.setTaskEnabled(velocity, true));
  BodyTwist back = BodyTwist::Zero();
  back[0] = -0.1;
  const CommandOutcome outcome = runtime.setVelocityFeedForward(velocity, back);
  ASSERT_TRUE(outcome) << outcome.reason;
  tick(100);  // past every transition
  EXPECT_NEAR(runtime.state().zeta[0], -0.1, 1e-3);
  EXPECT_LT(vehicle.thrusters.setpoints.sum(), 0.0);
}

TEST_F(Runtime, RefusedCommandsComeBackWithTheirReason) {
  const CommandOutcome piston = runtime.commandPiston(runtime.pistonExtended() + 1.0);
  EXPECT_FALSE(piston);
  EXPECT_NE(piston.reason.find("outside its range"), std::string::npos) << piston.reason;
  const CommandOutcome factor = runtime.setFeedForwardFactor(1.5);
  EXPECT_FALSE(factor);
  EXPECT_NE(factor.reason.find("[0, 1]"), std::string::npos) << factor.reason;
  // A heading task takes no body twist.
  const CommandOutcome twist =
      runtime.setVelocityFeedForward(task("auv_heading"), BodyTwist::Zero());
  EXPECT_FALSE(twist);
  EXPECT_NE(twist.reason.find("auv_heading"), std::string::npos) << twist.reason;
  // The ECA's trajectory controller cannot start while its velocity controller
  // claims the same joints.
  const CommandOutcome clash =
      runtime.switchControllers({*runtime.findController("eca_trajectory")}, {});
  EXPECT_FALSE(clash);
  EXPECT_FALSE(clash.reason.empty());
}

TEST_F(Runtime, ATouchSwapsTheProbeTasks) {
  tick();
  const Eigen::Isometry3d tip = runtime.pipeline().data().oMf[static_cast<std::size_t>(
      runtime.pipeline().model().roleFrame("probe_tip"))];
  ASSERT_TRUE(runtime.beginContact(tip * Eigen::Translation3d(0.0, 0.0, 0.05), 20.0));
  tick();
  EXPECT_TRUE(runtime.taskTracking(task("bravo_ee_compliant_pose")).enabled);
  EXPECT_FALSE(runtime.taskTracking(task("bravo_ee_pose")).enabled);
  EXPECT_TRUE(runtime.contactReport().active);
  EXPECT_DOUBLE_EQ(runtime.contactReport().desired_force, 20.0);
  ASSERT_TRUE(runtime.endContact());
  EXPECT_FALSE(runtime.taskTracking(task("bravo_ee_compliant_pose")).enabled);
  EXPECT_TRUE(runtime.taskTracking(task("bravo_ee_pose")).enabled);
  EXPECT_FALSE(runtime.beginContact(tip, -1.0));
}

// The touch's position error is measured across the probe axis: a target
// 5 cm behind the tip along the axis (where the force control decides) is
// no error, 4 cm beside it is 4 cm.
TEST_F(Runtime, ContactPositionErrorIgnoresTheProbeAxis) {
  tick();
  const Eigen::Isometry3d tip = runtime.pipeline().data().oMf[static_cast<std::size_t>(
      runtime.pipeline().model().roleFrame("probe_tip"))];
  ASSERT_TRUE(runtime.beginContact(tip * Eigen::Translation3d(0.0, 0.0, 0.05), 20.0));
  EXPECT_LT(runtime.contactReport().position_error, 1e-9);
  ASSERT_TRUE(runtime.beginContact(tip * Eigen::Translation3d(0.04, 0.0, 0.05), 20.0));
  EXPECT_NEAR(runtime.contactReport().position_error, 0.04, 1e-9);
}

TEST_F(Runtime, TrajectoriesRunOnTheArmsTrajectoryController) {
  const ArmId eca = *runtime.findArm("eca");
  ASSERT_TRUE(runtime.startTrajectory(eca, *runtime.findTrajectory(eca, "eca_fold"), false));
  tick();
  EXPECT_EQ(runtime.trajectoryProgress(eca), Progress::kRunning);
  ASSERT_TRUE(runtime.cancelTrajectory(eca));
  EXPECT_NE(runtime.trajectoryProgress(eca), Progress::kRunning);
}

TEST_F(Runtime, TareReachesTheSensorAndEveryTickReachesTheLocalizer) {
  runtime.tareForceSensor();
  EXPECT_EQ(vehicle.ft.tares, 1);
  tick(3);
  EXPECT_EQ(localizer.poses, 3);
}

TEST_F(Runtime, ALatchedFaultIsListedRefusesTheArmAndClearsOnceTheDeviceIsOk) {
  const std::optional<DeviceId> bravo = runtime.findDevice("bravo");
  ASSERT_TRUE(bravo.has_value());
  const std::optional<DeviceId> piston = runtime.findDevice("eca_piston");  // by its joint
  ASSERT_TRUE(piston.has_value());
  EXPECT_EQ(runtime.findDevice("piston")->index, piston->index);
  EXPECT_FALSE(runtime.findDevice("sonar").has_value());
  EXPECT_EQ(runtime.latchedFaults(), "");
  vehicle.bravo.health_.state = drivers::DeviceState::kFault;
  vehicle.bravo.health_.reason = "feedback timeout";
  tick();
  EXPECT_TRUE(runtime.faultLatched(*bravo));
  EXPECT_FALSE(runtime.faultLatched(*piston));
  EXPECT_EQ(runtime.latchedFaults(), "bravo: feedback timeout");
  const ArmId arm = *runtime.findArm("bravo");
  const CommandOutcome fold =
      runtime.startTrajectory(arm, *runtime.findTrajectory(arm, "bravo_fold"), true);
  EXPECT_FALSE(fold);
  EXPECT_NE(fold.reason.find("device 'bravo' has a latched fault (feedback timeout)"),
            std::string::npos)
      << fold.reason;
  const CommandOutcome early = runtime.clearFault(*bravo);
  EXPECT_FALSE(early);
  EXPECT_NE(early.reason.find("'bravo' is fault"), std::string::npos) << early.reason;
  vehicle.bravo.health_.state = drivers::DeviceState::kOk;
  tick();
  EXPECT_TRUE(runtime.faultLatched(*bravo));
  EXPECT_TRUE(runtime.clearFault(*bravo));
  EXPECT_FALSE(runtime.faultLatched(*bravo));
  EXPECT_EQ(runtime.latchedFaults(), "");
}

}  // namespace
}  // namespace uvms::mission
