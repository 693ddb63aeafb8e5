// The vehicle runtime over scripted devices: the control tick is
// allocation-free, a bad sensor or a faulted device stops all motion, and
// the Robot calls reach the solver and the controllers.

#include "mission/runtime/vehicle_runtime.hpp"

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms::mission {
namespace {

using drivers::DeviceHealth;
using drivers::DeviceState;

/// A device that reports whatever health the test sets.
template <typename Base>
class Scripted : public Base {
 public:
  const char* name() const noexcept override { return name_; }
  void start(double) override { health_.state = DeviceState::kOk; }
  void update(double now) noexcept override { health_.last_feedback = now; }
  void stop() noexcept override { health_.state = DeviceState::kOffline; }
  DeviceHealth health() const noexcept override { return health_; }
  DeviceHealth health_;
  const char* name_ = "scripted";
};

class Joints final : public Scripted<drivers::JointDevice> {
 public:
  Joints(std::vector<std::string> names, Eigen::VectorXd start) : names_(std::move(names)) {
    feedback_.position = std::move(start);
    feedback_.velocity = Eigen::VectorXd::Zero(feedback_.position.size());
    feedback_.effort = Eigen::VectorXd::Zero(feedback_.position.size());
    velocity = feedback_.velocity;
  }
  const std::vector<std::string>& jointNames() const noexcept override { return names_; }
  const drivers::JointFeedback& feedback() const noexcept override { return feedback_; }
  void commandVelocity(const Eigen::Ref<const Eigen::VectorXd>& v) noexcept override {
    velocity = v;
  }
  bool commandPosition(const Eigen::Ref<const Eigen::VectorXd>& p) noexcept override {
    position_command = p[0];
    return true;
  }
  drivers::JointFeedback feedback_;
  Eigen::VectorXd velocity;
  double position_command = -1.0;

 private:
  std::vector<std::string> names_;
};

class Thrusters final : public Scripted<drivers::ThrusterDevice> {
 public:
  int thrusterCount() const noexcept override { return 6; }
  void commandSetpoints(const Eigen::Ref<const Eigen::VectorXd>& s) noexcept override {
    setpoints = s;
  }
  const drivers::ThrusterFeedback& feedback() const noexcept override { return feedback_; }
  Eigen::VectorXd setpoints = Eigen::VectorXd::Zero(6);
  drivers::ThrusterFeedback feedback_;
};

class Ft final : public Scripted<drivers::ForceTorqueDevice> {
 public:
  const drivers::WrenchSample& sample() const noexcept override { return sample_; }
  void requestTare() noexcept override { ++tares; }
  drivers::WrenchSample sample_;
  int tares = 0;
};

class Navigation final : public Scripted<drivers::NavigationDevice> {
 public:
  const drivers::NavigationSample& sample() const noexcept override { return sample_; }
  drivers::NavigationSample sample_;
};

class NoLocalizer final : public StructureLocalizer {
 public:
  void start(double) override {}
  Progress poll(double, StructureFix& fix) override {
    fix.failure = "no camera in this test";
    return Progress::kFailed;
  }
};

struct Fixture : ::testing::Test {
  Joints eca{{"eca_joint1", "eca_joint2", "eca_joint3", "eca_joint4"},
             Eigen::Vector4d(0.0, -0.5, 1.0, 0.0)};
  Joints bravo{{"bravo_joint1", "bravo_joint2", "bravo_joint3", "bravo_joint4", "bravo_joint5",
                "bravo_joint6"},
               (Eigen::VectorXd(6) << 0.0, 0.5, 0.5, 0.0, -1.5, 0.0).finished()};
  Joints piston{{"eca_piston"}, Eigen::VectorXd::Zero(1)};
  Thrusters thrusters;
  Ft ft;
  Navigation navigation;
  NoLocalizer localizer;
  VehicleRuntime runtime{
      loadRuntimeConfig(ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml")),
      VehicleDevices{eca, bravo, piston, thrusters, ft, navigation}, localizer};

  void SetUp() override {
    navigation.sample_.position << 10.0, 5.0, 8.0;
    runtime.start(0.0);
  }
  TaskId task(std::string_view name) const { return runtime.findTask(name).value(); }
  TaskTracking tracking(std::string_view name) const { return runtime.taskTracking(task(name)); }
};

TEST_F(Fixture, ControlTickAllocatesNothing) {
  for (int i = 1; i <= 10; ++i) {
    runtime.controlTick(0.01 * i);
  }
  ASSERT_TRUE(runtime.setTaskEnabled(task("bravo_ee_pose"), true).ok);
  testing::AllocationCounter counter;
  for (int i = 11; i <= 1000; ++i) {
    navigation.sample_.linear_velocity.x() = 0.01 * std::sin(0.1 * i);
    runtime.controlTick(0.01 * i);
  }
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_EQ(runtime.state().status, TickStatus::kOk);
}

TEST_F(Fixture, HoldsStationWhereItStarted) {
  runtime.controlTick(0.01);
  // At the start pose every vehicle task is satisfied: no vehicle motion asked.
  EXPECT_LT(runtime.state().zeta.head<6>().norm(), 1e-9);
  EXPECT_LT(tracking("auv_position").position_error, 1e-9);
}

TEST_F(Fixture, ADisplacedVehicleIsDrivenBack) {
  navigation.sample_.position.x() += 1.0;  // 1 m north of the held position
  runtime.controlTick(0.01);
  // Surge (body x = north at zero yaw) must be commanded backwards.
  EXPECT_LT(runtime.state().zeta[kSurge], -0.01);
  EXPECT_NEAR(tracking("auv_position").position_error, 1.0, 1e-9);
}

TEST_F(Fixture, NonFiniteNavigationStopsAllMotion) {
  navigation.sample_.position.x() += 1.0;
  runtime.controlTick(0.01);
  navigation.sample_.linear_velocity.x() = std::nan("");
  runtime.controlTick(0.02);
  EXPECT_EQ(runtime.state().status, TickStatus::kNonFiniteState);
  EXPECT_EQ(thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(bravo.velocity.cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(Fixture, AFaultedDeviceStopsAllMotion) {
  navigation.sample_.position.x() += 1.0;
  runtime.controlTick(0.01);
  EXPECT_GT(thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  bravo.name_ = "bravo";
  bravo.health_.state = DeviceState::kFault;
  bravo.health_.reason = "no feedback within the watchdog timeout";
  runtime.controlTick(0.02);
  EXPECT_EQ(runtime.state().status, TickStatus::kDeviceFault);
  EXPECT_EQ(thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  ASSERT_NE(runtime.state().faulted_device, nullptr);
  EXPECT_STREQ(runtime.state().faulted_device, "bravo");
  EXPECT_STREQ(runtime.state().fault_reason, "no feedback within the watchdog timeout");
  bravo.health_.state = DeviceState::kOk;
  runtime.controlTick(0.03);
  EXPECT_EQ(runtime.state().status, TickStatus::kOk);
  EXPECT_EQ(runtime.state().faulted_device, nullptr);
}

TEST_F(Fixture, ContactSwapsTheProbeTasks) {
  runtime.controlTick(0.01);
  ASSERT_TRUE(runtime.beginContact(Eigen::Isometry3d::Identity(), 20.0).ok);
  runtime.controlTick(0.02);
  EXPECT_DOUBLE_EQ(runtime.state().desired_force, 20.0);
  EXPECT_TRUE(tracking("bravo_ee_compliant_pose").enabled);
  EXPECT_FALSE(tracking("bravo_ee_pose").enabled);
  EXPECT_TRUE(runtime.contactReport().active);
  ASSERT_TRUE(runtime.endContact().ok);
  EXPECT_FALSE(tracking("bravo_ee_compliant_pose").enabled);
  EXPECT_TRUE(tracking("bravo_ee_pose").enabled);
}

// The touch's position error is measured across the probe axis: a target
// 5 cm behind the tip along the axis (where the force control decides) is
// no error, 4 cm beside it is 4 cm.
TEST_F(Fixture, ContactPositionErrorIgnoresTheProbeAxis) {
  runtime.controlTick(0.01);
  const Eigen::Isometry3d tip = runtime.data().oMf[runtime.model().roleFrame("probe_tip")];
  ASSERT_TRUE(runtime.beginContact(tip * Eigen::Translation3d(0.0, 0.0, 0.05), 20.0).ok);
  EXPECT_LT(runtime.contactReport().position_error, 1e-9);
  ASSERT_TRUE(runtime.beginContact(tip * Eigen::Translation3d(0.04, 0.0, 0.05), 20.0).ok);
  EXPECT_NEAR(runtime.contactReport().position_error, 0.04, 1e-9);
  EXPECT_DOUBLE_EQ(runtime.contactReport().settled_time, 0.0);
}

TEST_F(Fixture, PistonCommandsGoToThePistonDevice) {
  ASSERT_TRUE(runtime.commandPiston(runtime.pistonExtended()).ok);
  runtime.controlTick(0.01);
  EXPECT_DOUBLE_EQ(piston.position_command, 0.08);
}

TEST_F(Fixture, UnknownNamesResolveToNothing) {
  EXPECT_FALSE(runtime.findTask("nope").has_value());
  EXPECT_FALSE(runtime.findController("nope").has_value());
  EXPECT_FALSE(runtime.findArm("nope").has_value());
  const std::optional<ArmId> bravo_arm = runtime.findArm("bravo");
  ASSERT_TRUE(bravo_arm.has_value());
  EXPECT_FALSE(runtime.findTrajectory(*bravo_arm, "nope").has_value());
}

// The velocity task takes the feed-forward as its setpoint (it refuses
// setFeedForward), so the attachment test's push is accepted.
TEST_F(Fixture, VehicleVelocityFeedForwardIsAccepted) {
  BodyTwist twist = BodyTwist::Zero();
  twist[kSurge] = -0.03;
  const CommandOutcome set = runtime.setVelocityFeedForward(task("auv_velocity"), twist);
  EXPECT_TRUE(set.ok) << set.reason;
}

TEST_F(Fixture, AFeedForwardFactorOutsideTheUnitIntervalIsRefused) {
  EXPECT_FALSE(runtime.setFeedForwardFactor(1.5).ok);
  EXPECT_TRUE(runtime.setFeedForwardFactor(0.5).ok);
}

TEST_F(Fixture, TareReachesSensorAndProcessing) {
  runtime.tareForceSensor();
  EXPECT_EQ(ft.tares, 1);
}

}  // namespace
}  // namespace uvms::mission
