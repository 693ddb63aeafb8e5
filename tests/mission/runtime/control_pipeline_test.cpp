// The control pipeline over scripted devices: it holds station where it
// starts, drives a displaced vehicle back, holds the vehicle on a bad sensor,
// latches a device fault and runs the safe-state policy while it is latched
// (free: thrust off; docked and probing: thrust, trim and the last valid
// feed-forward kept, the piston still acting, the faulted device at zero),
// and its tick allocates nothing on any path the mission takes (free
// flight, task switches, a trajectory, a touch in contact, docked with
// velocity control off, a fault while docked, its clearing).

#include "mission/runtime/control_pipeline.hpp"

#include <gtest/gtest.h>

#include "tests/mission/runtime/scripted_devices.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::mission {
namespace {

RuntimeConfig girona() {
  return loadRuntimeConfig(ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml"));
}

struct Pipeline : ::testing::Test {
  testing::ScriptedVehicle vehicle;
  ControlPipeline pipeline{girona(), vehicle.devices()};
  double now = 0.0;

  void SetUp() override {
    vehicle.navigation.sample_.position << 10.0, 5.0, 8.0;
    pipeline.startDevices(now);
    pipeline.start(now);
  }
  void tick(int ticks = 1) {
    for (int i = 0; i < ticks; ++i) {
      now += pipeline.controlPeriod();
      pipeline.tick(now);
    }
  }
  TaskPrioritySolver& solver() { return pipeline.taskPriority().solver(); }
  /// Docks with the piston read fully out; returns that extension [m].
  double dockWithThePistonOut() {
    JointControlStage& joints = pipeline.jointControl();
    const double extended = joints.pistonJoint().upper;
    EXPECT_TRUE(joints.commandPiston(extended));
    vehicle.piston.feedback_.position[0] = extended;
    tick();
    pipeline.setAnchored(true);
    return extended;
  }
  const TaskRoles& roles() { return pipeline.taskPriority().roles(); }
};

TEST_F(Pipeline, HoldsStationWhereItStarted) {
  tick();
  EXPECT_EQ(pipeline.state().status, TickStatus::kOk);
  EXPECT_LT(pipeline.state().zeta.head<6>().norm(), 1e-9);
  EXPECT_LT(solver().report(roles().vehicle_position).error_norm, 1e-9);
}

TEST_F(Pipeline, ADisplacedVehicleIsDrivenBack) {
  vehicle.navigation.sample_.position.x() += 1.0;  // 1 m north of the held position
  tick();
  // Surge (body x = north at zero yaw) commanded backwards, and thrust with it.
  EXPECT_LT(pipeline.state().zeta[kSurge], -0.01);
  EXPECT_GT(vehicle.thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(solver().report(roles().vehicle_position).error_norm, 1.0, 1e-9);
}

TEST_F(Pipeline, NonFiniteNavigationHoldsTheVehicle) {
  vehicle.navigation.sample_.position.x() += 1.0;
  tick();
  vehicle.navigation.sample_.linear_velocity.x() = std::nan("");
  tick();
  EXPECT_EQ(pipeline.state().status, TickStatus::kNonFiniteState);
  EXPECT_EQ(vehicle.thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(vehicle.bravo.velocity.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(pipeline.state().zeta.norm(), 0.0);
}

TEST_F(Pipeline, AFaultedDeviceHoldsTheVehicleAndIsNamed) {
  vehicle.navigation.sample_.position.x() += 1.0;
  tick();
  vehicle.bravo.health_.state = drivers::DeviceState::kFault;
  vehicle.bravo.health_.reason = "no feedback within the watchdog timeout";
  tick();
  EXPECT_EQ(pipeline.state().status, TickStatus::kDeviceFault);
  EXPECT_EQ(vehicle.thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  ASSERT_NE(pipeline.state().faulted_device, nullptr);
  EXPECT_STREQ(pipeline.state().faulted_device, "bravo");
  EXPECT_STREQ(pipeline.state().fault_reason, "no feedback within the watchdog timeout");
}

TEST_F(Pipeline, ATouchFeedsTheAdmittanceIntoTheCompliantTask) {
  tick();
  const Eigen::Isometry3d tip =
      pipeline.data().oMf[static_cast<std::size_t>(pipeline.model().roleFrame("probe_tip"))];
  pipeline.contact().beginTouch(tip, 20.0);
  ASSERT_EQ(solver().setEnabled(roles().probe_compliant_pose, true), CommandResult::kOk);
  solver().completeTransitions();
  vehicle.ft.sample_.wrench[2] = -5.0;  // the tool pushed back along the probe axis
  tick(5);
  EXPECT_TRUE(pipeline.state().contact.touching);
  EXPECT_DOUBLE_EQ(pipeline.state().contact.desired_force, 20.0);
  EXPECT_TRUE(solver().report(roles().probe_compliant_pose).enabled);
}

// Docked and anchored, a navigation estimate that drifts (here 1 cm, a
// minute of drift without position aiding) does not move the probe's
// target relative to the steel: the kinematics keep the anchored pose and
// the probe pose task sees no new error. The vehiclePose the attachment
// checks read keeps following the navigation. Released, the kinematics
// follow the navigation again.
TEST_F(Pipeline, AnchoredTheNavigationDriftDoesNotMoveTheArmsTargets) {
  tick();
  const auto tip_frame = static_cast<std::size_t>(pipeline.model().roleFrame("probe_tip"));
  const Eigen::Isometry3d tip = pipeline.data().oMf[tip_frame];
  ASSERT_EQ(solver().setSetpoint(roles().probe_pose, tip), CommandResult::kOk);
  ASSERT_EQ(solver().setEnabled(roles().probe_pose, true), CommandResult::kOk);
  solver().completeTransitions();
  pipeline.setAnchored(true);
  tick();
  EXPECT_TRUE(pipeline.state().anchored);
  vehicle.navigation.sample_.position.y() += 0.01;
  tick();
  EXPECT_NEAR(pipeline.state().sensed.vehicle_pose.translation().y(), 5.01, 1e-12);
  EXPECT_NEAR(pipeline.state().kinematic_pose.translation().y(), 5.0, 1e-12);
  EXPECT_LT((pipeline.data().oMf[tip_frame].translation() - tip.translation()).norm(), 1e-9);
  EXPECT_LT(solver().report(roles().probe_pose).error_norm, 1e-6);
  // Not anchored, the same drift is a 1 cm error the arm would chase.
  pipeline.setAnchored(false);
  tick();
  EXPECT_NEAR(pipeline.state().kinematic_pose.translation().y(), 5.01, 1e-12);
  EXPECT_GT(solver().report(roles().probe_pose).error_norm, 0.009);
}

TEST_F(Pipeline, TheTickAllocatesNothingOnAnyMissionPath) {
  tick(10);
  const Eigen::Isometry3d tip =
      pipeline.data().oMf[static_cast<std::size_t>(pipeline.model().roleFrame("probe_tip"))];
  JointControlStage& joints = pipeline.jointControl();
  const int eca = joints.findArm("eca");
  const int fold = joints.findTrajectory(eca, "eca_fold");
  ASSERT_GE(fold, 0);
  uvms::testing::AllocationCounter counter;
  const auto run = [&](int ticks) {
    for (int i = 0; i < ticks; ++i) {
      vehicle.navigation.sample_.linear_velocity.x() = 0.01 * std::sin(0.1 * (now / 0.01));
      tick();
    }
  };
  std::size_t allocations = 0;
  // Free flight with a task switch running.
  ASSERT_EQ(solver().setEnabled(roles().probe_pose, true), CommandResult::kOk);
  counter = {};
  run(200);
  allocations += counter.count();
  // A trajectory on the ECA (the switch itself is a tree-tick call, not timed).
  ASSERT_EQ(joints.startTrajectory(eca, fold, now), "");
  counter = {};
  run(200);
  allocations += counter.count();
  // Docked: surge, sway and yaw in thrust mode, with a touch in contact.
  pipeline.vehicleActuation().controller().setVelocityControl(
      {false, false, true, false, false, false});
  pipeline.contact().beginTouch(tip * Eigen::Translation3d(0.0, 0.0, 0.02), 20.0);
  ASSERT_EQ(solver().setEnabled(roles().probe_compliant_pose, true), CommandResult::kOk);
  vehicle.ft.sample_.wrench[2] = -15.0;
  counter = {};
  run(300);
  allocations += counter.count();
  EXPECT_TRUE(pipeline.state().contact.touching);
  // Docked (the magnet out), a device fault, its recovery (still latched)
  // and its clearing.
  ASSERT_TRUE(joints.commandPiston(joints.pistonJoint().upper));
  vehicle.piston.feedback_.position[0] = joints.pistonJoint().upper;
  pipeline.setAnchored(true);
  run(10);
  vehicle.eca.health_.state = drivers::DeviceState::kFault;
  counter = {};
  run(20);
  vehicle.eca.health_.state = drivers::DeviceState::kOk;
  run(20);
  allocations += counter.count();
  EXPECT_EQ(pipeline.state().status, TickStatus::kDeviceFault);
  EXPECT_TRUE(pipeline.state().faulted);
  EXPECT_TRUE(pipeline.state().safe_state.thrust);
  ASSERT_TRUE(pipeline.health().clear(pipeline.health().find("eca"), now));
  counter = {};
  run(20);
  allocations += counter.count();
  EXPECT_EQ(allocations, 0U);
  EXPECT_EQ(pipeline.state().status, TickStatus::kOk);
}

TEST_F(Pipeline, AFaultStaysLatchedWhenTheDeviceRecoversUntilCleared) {
  tick();
  vehicle.bravo.health_.state = drivers::DeviceState::kFault;
  vehicle.bravo.health_.reason = "feedback timeout";
  tick();
  vehicle.bravo.health_.state = drivers::DeviceState::kOk;
  vehicle.bravo.health_.reason = "ok";
  tick(10);
  EXPECT_EQ(pipeline.state().status, TickStatus::kDeviceFault);
  EXPECT_STREQ(pipeline.state().faulted_device, "bravo");
  EXPECT_STREQ(pipeline.state().fault_reason, "feedback timeout");
  ASSERT_TRUE(pipeline.health().clear(pipeline.health().find("bravo"), now));
  tick();
  EXPECT_EQ(pipeline.state().status, TickStatus::kOk);
}

// Probing (anchored, a touch pressing): the Bravo goes silent. The thrusters
// keep acting (they are not zeroed as in free flight) with the feed-forward
// of the last valid tick, the Bravo is commanded to zero, and the piston
// still takes its commands so that the magnet can be released; once the
// piston reads retracted the vehicle is free and the thrust goes to zero.
TEST_F(Pipeline, ProbingABravoFaultKeepsTheThrustAndTheLastFeedForwardUntilReleased) {
  JointControlStage& joints = pipeline.jointControl();
  ASSERT_TRUE(joints.commandPiston(joints.pistonJoint().upper));
  vehicle.piston.feedback_.position[0] = joints.pistonJoint().upper;
  tick();
  const Eigen::Isometry3d tip =
      pipeline.data().oMf[static_cast<std::size_t>(pipeline.model().roleFrame("probe_tip"))];
  pipeline.vehicleActuation().controller().setVelocityControl(
      {false, false, true, false, false, false});
  pipeline.setAnchored(true);
  pipeline.contact().beginTouch(tip * Eigen::Translation3d(0.0, 0.0, 0.02), 20.0);
  ASSERT_EQ(solver().setEnabled(roles().probe_compliant_pose, true), CommandResult::kOk);
  vehicle.ft.sample_.wrench[2] = -15.0;
  tick(20);
  const Wrench feedforward = pipeline.state().contact.feedforward;
  ASSERT_GT(feedforward.norm(), 1.0);
  vehicle.bravo.health_.state = drivers::DeviceState::kFault;
  vehicle.ft.sample_.wrench.setZero();  // whatever it reads now is not trusted
  tick();
  EXPECT_EQ(pipeline.state().status, TickStatus::kDeviceFault);
  EXPECT_EQ(pipeline.state().safe_state.phase, SafePhase::kProbing);
  EXPECT_EQ(pipeline.state().safe_state.feedforward, FeedForwardSource::kLastValid);
  EXPECT_GT(vehicle.thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(vehicle.bravo.velocity.cwiseAbs().maxCoeff(), 0.0);
  // The thrust mode DOFs (surge: no velocity loop) apply the held feed-forward.
  EXPECT_NEAR(pipeline.vehicleActuation().controller().wrench()[kSurge], feedforward[kSurge],
              1e-6 + 1e-3 * feedforward.norm());
  // Release: the piston is commanded in and, once it reads retracted, the
  // vehicle is free and the thrusters go to zero.
  ASSERT_TRUE(joints.commandPiston(joints.pistonJoint().lower));
  tick();
  EXPECT_DOUBLE_EQ(vehicle.piston.position[0], joints.pistonJoint().lower);
  EXPECT_TRUE(pipeline.state().attached);
  vehicle.piston.feedback_.position[0] = joints.pistonJoint().lower;
  tick();
  EXPECT_FALSE(pipeline.state().attached);
  EXPECT_EQ(pipeline.state().safe_state.phase, SafePhase::kFreeSwimming);
  EXPECT_EQ(vehicle.thrusters.setpoints.cwiseAbs().maxCoeff(), 0.0);
}

// The navigation's drift since anchoring is the uncertainty it gathered
// since then, not its absolute one (no position fix down here for minutes).
TEST_F(Pipeline, TheDriftSinceAnchoringIsTheUncertaintyGatheredSinceThen) {
  vehicle.navigation.sample_.position_stddev = 0.5;
  tick();
  EXPECT_DOUBLE_EQ(pipeline.driftStddevSinceAnchored(), 0.0);  // not anchored
  pipeline.setAnchored(true);
  vehicle.navigation.sample_.position_stddev = 1.3;
  tick();
  EXPECT_NEAR(pipeline.driftStddevSinceAnchored(), 1.2, 1e-12);  // sqrt(1.69 - 0.25)
  vehicle.navigation.sample_.position_stddev = std::nan("");
  tick();
  EXPECT_DOUBLE_EQ(pipeline.driftStddevSinceAnchored(), 0.0);  // unknown widens nothing
  pipeline.setAnchored(false);
  EXPECT_DOUBLE_EQ(pipeline.driftStddevSinceAnchored(), 0.0);
}

// Undocking: the piston is lost half-way in. A reading 5 mm behind its
// anchored position, taken while its device was healthy, already released
// the magnet (its gap is that retraction at least), so the recovery need not
// wait for the lost piston; a reading just short of it, then the loss,
// leaves the vehicle attached.
TEST_F(Pipeline, APistonReadFiveMillimetresBehindItsAnchoredPositionHasReleased) {
  const double extended = dockWithThePistonOut();
  pipeline.setAnchored(false);
  ASSERT_TRUE(pipeline.state().attached);
  vehicle.piston.feedback_.position[0] = extended - 0.0045;
  tick();
  EXPECT_TRUE(pipeline.state().attached);
  vehicle.piston.feedback_.position[0] = extended - 0.0055;
  tick();
  EXPECT_FALSE(pipeline.state().attached);
  vehicle.piston.health_.state = drivers::DeviceState::kFault;
  tick();
  EXPECT_FALSE(pipeline.state().attached);
}

TEST_F(Pipeline, APistonLostBeforeItWasReadBehindItsGapLeavesTheVehicleAttached) {
  const double extended = dockWithThePistonOut();
  vehicle.piston.feedback_.position[0] = extended - 0.004;
  tick();
  vehicle.piston.health_.state = drivers::DeviceState::kFault;
  vehicle.piston.feedback_.position[0] = pipeline.jointControl().pistonJoint().lower;
  tick();
  EXPECT_TRUE(pipeline.state().attached);
}

// A retracted piston's measurement, with its sensor noise, can read a
// hair below the stroke: the runtime still starts and holds it at the end
// of the stroke.
TEST(PipelineStart, APistonMeasuredJustOutsideItsStrokeIsHeldAtItsEnd) {
  testing::ScriptedVehicle vehicle;
  vehicle.piston.feedback_.position[0] = -1e-4;
  ControlPipeline pipeline{girona(), vehicle.devices()};
  pipeline.startDevices(0.0);
  ASSERT_NO_THROW(pipeline.start(0.0));
  pipeline.tick(0.01);
  EXPECT_EQ(pipeline.state().status, TickStatus::kOk);
  EXPECT_DOUBLE_EQ(vehicle.piston.position[0], pipeline.jointControl().pistonJoint().lower);
}

TEST_F(Pipeline, PistonPositionCommandsReachThePistonDevice) {
  JointControlStage& joints = pipeline.jointControl();
  ASSERT_TRUE(joints.commandPiston(joints.pistonJoint().upper));
  tick();
  EXPECT_DOUBLE_EQ(vehicle.piston.position[0], joints.pistonJoint().upper);
  EXPECT_FALSE(joints.commandPiston(joints.pistonJoint().upper + 1.0));
}

}  // namespace
}  // namespace uvms::mission
