#include "libuvms/tp/task_priority_solver.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "libuvms/common/clock.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/vehicle_velocity_task.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms {
namespace {

using testing::girona1000;
using testing::idOf;
using Twist = Eigen::Matrix<double, 6, 1>;

class SolverTest : public ::testing::Test {
 protected:
  SolverTest()
      : model_(girona1000()),
        hierarchy_(loadTaskHierarchy(model_, testing::defaultHierarchyPath())),
        solver_(model_, hierarchy_),
        data_(model_) {
    std::mt19937 rng(42);
    config_ = testing::randomLevelConfiguration(model_, rng, 0.3);
    forwardKinematics(model_, data_, config_.vehicle_pose, config_.q);
  }

  SolveStatus tick(double dt = 0.01) {
    forwardKinematics(model_, data_, config_.vehicle_pose, config_.q);
    const SolveStatus status = solver_.solve(data_, nu_, clock_.now());
    clock_.advance(dt);
    return status;
  }

  const Model& model_;
  TaskHierarchy hierarchy_;
  TaskPrioritySolver solver_;
  Data data_;
  testing::Configuration config_;
  Twist nu_ = Twist::Zero();
  ManualClock clock_;
};

TEST_F(SolverTest, CommandsAddressTasksByHandleAndCheckWhatTheyGet) {
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_pose"), true), CommandResult::kOk);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_pose"), true), CommandResult::kUnknownTask);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"), 0.3), CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"), Eigen::Isometry3d::Identity()),
            CommandResult::kWrongSetpointKind);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_position"), Eigen::Vector3d(1, 2, 3)),
            CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_velocity"), Eigen::Vector3d(1, 2, 3)),
            CommandResult::kWrongSize);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"), std::nan("")),
            CommandResult::kNotFinite);
  EXPECT_EQ(
      solver_.setFeedForward(idOf(solver_, "bravo_ee_pose"), Eigen::Matrix<double, 6, 1>::Zero()),
      CommandResult::kOk);
  EXPECT_EQ(solver_.setFeedForward(idOf(solver_, "bravo_ee_pose"), Eigen::Vector3d::Zero()),
            CommandResult::kWrongSize);
  EXPECT_STREQ(toString(CommandResult::kUnknownTask), "unknown task");
  EXPECT_EQ(solver_.setEnabled(TaskId(), true), CommandResult::kUnknownTask);
  EXPECT_EQ(solver_.setFeedForward(TaskId(hierarchy_.size()), Eigen::Vector3d::Zero()),
            CommandResult::kUnknownTask);
  EXPECT_TRUE(solver_.report(idOf(solver_, "bravo_ee_pose")).enabled);
}

TEST_F(SolverTest, EnablingRampsTheWeightByTheInjectedClock) {
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_EQ(solver_.report(idOf(solver_, "auv_position")).weight,
            1.0);  // enabled at start, no ramp
  EXPECT_EQ(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 0.0);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_pose"), true), CommandResult::kOk);
  // A command between two ticks counts from the earlier one: at t = 0.25 the
  // 1 s transition is a quarter through, smoothstep 0.25^2 (3 - 0.5) = 0.15625.
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 0.15625, 1e-12);
  EXPECT_TRUE(solver_.report(idOf(solver_, "bravo_ee_pose")).active);
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 0.5, 1e-12);
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 0.84375, 1e-12);
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_EQ(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 1.0);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_pose"), false), CommandResult::kOk);
  solver_.completeTransitions();
  EXPECT_EQ(solver_.report(idOf(solver_, "bravo_ee_pose")).weight, 0.0);
}

TEST_F(SolverTest, ATaskWithoutSetpointHoldsWhereItWasWhenEnabled) {
  const double start = heading(config_.vehicle_pose.linear());
  ASSERT_EQ(tick(), SolveStatus::kOk);
  // Turn the vehicle by hand: the heading task holds the heading of its first tick.
  config_.vehicle_pose.linear() =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      config_.vehicle_pose.linear();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "auv_heading")).error[0],
              wrapAngle(start - (start + 0.2)), 1e-9);
  // Disabled (and ramped out), it forgets; enabled again, it holds the new heading.
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "auv_heading"), false), CommandResult::kOk);
  solver_.completeTransitions();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "auv_heading"), true), CommandResult::kOk);
  solver_.completeTransitions();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "auv_heading")).error[0], 0.0, 1e-12);
  // A setpoint given after the disable command survives the ramp-out.
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "auv_heading"), false), CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"), 1.0), CommandResult::kOk);
  solver_.completeTransitions();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "auv_heading"), true), CommandResult::kOk);
  solver_.completeTransitions();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_NEAR(solver_.report(idOf(solver_, "auv_heading")).error[0],
              wrapAngle(1.0 - heading(config_.vehicle_pose.linear())), 1e-12);
}

// The attachment test: docked (vehicle position and heading tasks off), the
// mission pushes the vehicle backwards through the feed-forward of Table 1's
// task 4 (gain 0). The push reaches zeta as commanded, whatever the vehicle
// measures, and a push of the wrong size is refused without changing it.
TEST_F(SolverTest, VehicleVelocityFeedForwardMovesTheVehicleAsCommanded) {
  const TaskId velocity = hierarchy_.require("auv_velocity", "test");
  const auto& task = static_cast<const VehicleVelocityTask&>(hierarchy_.task(velocity));
  ASSERT_EQ(task.gain().norm(), 0.0);
  ASSERT_EQ(solver_.setEnabled(hierarchy_.require("auv_position", "test"), false),
            CommandResult::kOk);
  ASSERT_EQ(solver_.setEnabled(hierarchy_.require("auv_heading", "test"), false),
            CommandResult::kOk);
  ASSERT_EQ(solver_.setEnabled(velocity, true), CommandResult::kOk);
  Twist push = Twist::Zero();
  push[kSurge] = -0.1;
  ASSERT_EQ(solver_.setFeedForward(velocity, task.rowsOf(push)), CommandResult::kOk);
  solver_.completeTransitions();
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_LT((solver_.zeta().head<6>() - push).norm(), 1e-12) << solver_.zeta().transpose();
  EXPECT_EQ(solver_.zeta().tail(model_.nv - 6).norm(), 0.0);
  nu_ << 0.05, -0.02, 0.0, 0.0, 0.0, 0.01;  // gain 0: the measurement does not matter
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_LT((solver_.zeta().head<6>() - push).norm(), 1e-12);
  // Six values for its four rows (surge, sway, heave, yaw).
  EXPECT_EQ(solver_.setFeedForward(velocity, Twist::Constant(0.1)), CommandResult::kWrongSize);
  ASSERT_EQ(tick(), SolveStatus::kOk);
  EXPECT_LT((solver_.zeta().head<6>() - push).norm(), 1e-12);
}

TEST_F(SolverTest, NonFiniteInputStopsEverything) {
  ASSERT_EQ(tick(), SolveStatus::kOk);
  nu_[0] = std::nan("");
  EXPECT_EQ(tick(), SolveStatus::kNonFiniteInput);
  EXPECT_EQ(solver_.zeta().norm(), 0.0);
  nu_[0] = 0.0;
  config_.q[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(tick(), SolveStatus::kNonFiniteInput);
  config_.q[3] = 0.0;
  EXPECT_EQ(tick(), SolveStatus::kOk);
}

TEST_F(SolverTest, FarSetpointsAreScaledIntoTheLimitsKeepingDirection) {
  // 20 m away and a quarter turn: every task saturates, the vehicle limits bind.
  EXPECT_EQ(solver_.setSetpoint(
                idOf(solver_, "auv_position"),
                Eigen::Vector3d(config_.vehicle_pose.translation() + Eigen::Vector3d(20, -5, 3))),
            CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"),
                                heading(config_.vehicle_pose.linear()) + M_PI / 2),
            CommandResult::kOk);
  ASSERT_EQ(tick(), SolveStatus::kOk);
  const Eigen::VectorXd& zeta = solver_.zeta();
  const VelocityVector& limits = hierarchy_.velocityLimits();
  EXPECT_LT(solver_.scale(), 1.0);
  double largest_ratio = 0.0;
  for (int i = 0; i < model_.nv; ++i) {
    EXPECT_LE(std::abs(zeta[i]), limits[i] * (1 + 1e-12)) << i;
    largest_ratio = std::max(largest_ratio, std::abs(zeta[i]) / limits[i]);
  }
  EXPECT_NEAR(largest_ratio, 1.0, 1e-12);  // one component exactly at its limit
  // Direction kept: the achieved position velocity is parallel to sigma_dot_ref.
  const TaskReport& position = solver_.report(idOf(solver_, "auv_position"));
  EXPECT_NEAR(position.achieved.normalized().dot(position.sigma_dot_ref.normalized()), 1.0, 1e-9);
  EXPECT_NEAR(position.achieved.norm(), solver_.scale() * position.sigma_dot_ref.norm(), 1e-9);
  // Uncontrolled roll and pitch get nothing.
  EXPECT_EQ(zeta[kRoll], 0.0);
  EXPECT_EQ(zeta[kPitch], 0.0);
}

// Many ticks through everything the mission does between and during ticks:
// task switches and swaps (with ramps), setpoint changes, the compliant
// setpoint written every tick, joints driven into their limits so set rows
// enter and leave the hierarchy. Not one heap allocation.
TEST_F(SolverTest, TicksAndCommandsDoNotAllocate) {
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "eca_ee_pose"), true), CommandResult::kOk);
  EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_pose"), true), CommandResult::kOk);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  int switches = 0;
  int passes_above_one = 0;
  const int activations_before = solver_.report(idOf(solver_, "joint_limits")).activations;
  ASSERT_EQ(tick(), SolveStatus::kOk);
  // A named vector: an expression such as Vector6d::Zero() bound to the
  // solver's Eigen::Ref<const VectorXd> parameter is evaluated into a heap
  // temporary.
  const Eigen::Matrix<double, 6, 1> no_feed_forward = Eigen::Matrix<double, 6, 1>::Zero();
  testing::AllocationCounter counter;
  for (int step = 0; step < 3000; ++step) {
    if (step % 10 == 0) {
      forwardKinematics(model_, data_, config_.vehicle_pose, config_.q);
      const Eigen::Isometry3d tip = data_.oMf[model_.roleFrame("probe_tip")];
      Eigen::Isometry3d goal = tip;
      // Far goals (up to 1 m) push the arms into their limits.
      goal.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
      EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "bravo_ee_pose"), goal), CommandResult::kOk);
      Eigen::Isometry3d magnet = data_.oMf[model_.roleFrame("magnet")];
      magnet.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
      EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "eca_ee_pose"), magnet), CommandResult::kOk);
      if (step % 200 == 0) {
        const bool compliant = (step / 200) % 2 == 1;
        EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_pose"), !compliant),
                  CommandResult::kOk);
        EXPECT_EQ(solver_.setEnabled(idOf(solver_, "bravo_ee_compliant_pose"), compliant),
                  CommandResult::kOk);
        EXPECT_EQ(solver_.setEnabled(idOf(solver_, "auv_velocity"), !compliant),
                  CommandResult::kOk);
        ++switches;
      }
    }
    Eigen::Isometry3d deformed = data_.oMf[model_.roleFrame("probe_tip")];
    deformed.translation().z() += 0.01;
    EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "bravo_ee_compliant_pose"), deformed),
              CommandResult::kOk);
    if (step % 10 == 5) {
      // The other command forms the mission uses, unknown names included.
      EXPECT_EQ(solver_.setSetpoint(idOf(solver_, "auv_heading"), 0.1 * offset(rng)),
                CommandResult::kOk);
      EXPECT_EQ(
          solver_.setSetpoint(idOf(solver_, "auv_position"), config_.vehicle_pose.translation()),
          CommandResult::kOk);
      EXPECT_EQ(
          solver_.setSetpoint(idOf(solver_, "auv_velocity"), Eigen::Vector4d(-0.1, 0.0, 0.0, 0.0)),
          CommandResult::kOk);
      EXPECT_EQ(solver_.setFeedForward(idOf(solver_, "bravo_ee_compliant_pose"), no_feed_forward),
                CommandResult::kOk);
      EXPECT_EQ(solver_.setEnabled(TaskId(), true), CommandResult::kUnknownTask);
    }
    ASSERT_EQ(tick(), SolveStatus::kOk);
    passes_above_one += solver_.passes() > 1 ? 1 : 0;
    testing::integrate(model_, config_, solver_.zeta(), 0.01);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GE(switches, 10);
  // The run did exercise the set task: rows entered, after a pass without them.
  EXPECT_GT(solver_.report(idOf(solver_, "joint_limits")).activations, activations_before + 5);
  EXPECT_GT(passes_above_one, 10);
}

}  // namespace
}  // namespace uvms
