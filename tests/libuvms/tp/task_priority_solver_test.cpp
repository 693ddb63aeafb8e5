#include "libuvms/tp/task_priority_solver.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "libuvms/common/clock.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms {
namespace {

using testing::girona1000;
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

TEST_F(SolverTest, CommandsAddressTasksByNameAndCheckWhatTheyGet) {
  EXPECT_EQ(solver_.setEnabled("bravo_ee_pose", true), CommandResult::kOk);
  EXPECT_EQ(solver_.setEnabled("bravo_pose", true), CommandResult::kUnknownTask);
  EXPECT_EQ(solver_.setSetpoint("auv_heading", 0.3), CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint("auv_heading", Eigen::Isometry3d::Identity()),
            CommandResult::kWrongSetpointKind);
  EXPECT_EQ(solver_.setSetpoint("auv_position", Eigen::Vector3d(1, 2, 3)), CommandResult::kOk);
  EXPECT_EQ(solver_.setSetpoint("auv_velocity", Eigen::Vector3d(1, 2, 3)),
            CommandResult::kWrongSize);
  EXPECT_EQ(solver_.setSetpoint("auv_heading", std::nan("")), CommandResult::kNotFinite);
  EXPECT_EQ(solver_.setFeedForward("bravo_ee_pose", Eigen::Matrix<double, 6, 1>::Zero()),
            CommandResult::kOk);
  EXPECT_EQ(solver_.setFeedForward("bravo_ee_pose", Eigen::Vector3d::Zero()),
            CommandResult::kWrongSize);
  EXPECT_STREQ(toString(CommandResult::kUnknownTask), "unknown task");
  EXPECT_EQ(solver_.report("nope"), nullptr);
  ASSERT_NE(solver_.report("bravo_ee_pose"), nullptr);
  EXPECT_TRUE(solver_.report("bravo_ee_pose")->enabled);
}

TEST_F(SolverTest, EnablingRampsTheWeightByTheInjectedClock) {
  ASSERT_EQ(tick(0.25), SolveStatus::kOk);
  EXPECT_EQ(solver_.report("auv_position")->weight, 1.0);  // enabled at start, no ramp
  EXPECT_EQ(solver_.report("bravo_ee_pose")->weight, 0.0);
  solver_.setEnabled("bravo_ee_pose", true);
  // A command between two ticks counts from the earlier one: at t = 0.25 the
  // 1 s transition is a quarter through, smoothstep 0.25^2 (3 - 0.5) = 0.15625.
  tick(0.25);
  EXPECT_NEAR(solver_.report("bravo_ee_pose")->weight, 0.15625, 1e-12);
  EXPECT_TRUE(solver_.report("bravo_ee_pose")->active);
  tick(0.25);
  EXPECT_NEAR(solver_.report("bravo_ee_pose")->weight, 0.5, 1e-12);
  tick(0.25);
  EXPECT_NEAR(solver_.report("bravo_ee_pose")->weight, 0.84375, 1e-12);
  tick(0.25);
  EXPECT_EQ(solver_.report("bravo_ee_pose")->weight, 1.0);
  solver_.setEnabled("bravo_ee_pose", false);
  solver_.completeTransitions();
  EXPECT_EQ(solver_.report("bravo_ee_pose")->weight, 0.0);
}

TEST_F(SolverTest, ATaskWithoutSetpointHoldsWhereItWasWhenEnabled) {
  const double start = heading(config_.vehicle_pose.linear());
  tick();
  // Turn the vehicle by hand: the heading task holds the heading of its first tick.
  config_.vehicle_pose.linear() =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      config_.vehicle_pose.linear();
  tick();
  EXPECT_NEAR(solver_.report("auv_heading")->error[0], wrapAngle(start - (start + 0.2)), 1e-9);
  // Disabled (and ramped out), it forgets; enabled again, it holds the new heading.
  solver_.setEnabled("auv_heading", false);
  solver_.completeTransitions();
  tick();
  solver_.setEnabled("auv_heading", true);
  solver_.completeTransitions();
  tick();
  EXPECT_NEAR(solver_.report("auv_heading")->error[0], 0.0, 1e-12);
  // A setpoint given after the disable command survives the ramp-out.
  solver_.setEnabled("auv_heading", false);
  solver_.setSetpoint("auv_heading", 1.0);
  solver_.completeTransitions();
  tick();
  solver_.setEnabled("auv_heading", true);
  solver_.completeTransitions();
  tick();
  EXPECT_NEAR(solver_.report("auv_heading")->error[0],
              wrapAngle(1.0 - heading(config_.vehicle_pose.linear())), 1e-12);
}

TEST_F(SolverTest, NonFiniteInputStopsEverything) {
  tick();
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
  solver_.setSetpoint("auv_position", Eigen::Vector3d(config_.vehicle_pose.translation() +
                                                      Eigen::Vector3d(20, -5, 3)));
  solver_.setSetpoint("auv_heading", heading(config_.vehicle_pose.linear()) + M_PI / 2);
  tick();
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
  const TaskReport& position = *solver_.report("auv_position");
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
  solver_.setEnabled("eca_ee_pose", true);
  solver_.setEnabled("bravo_ee_pose", true);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  int switches = 0;
  int passes_above_one = 0;
  const int activations_before = solver_.report("joint_limits")->activations;
  tick();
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
      solver_.setSetpoint("bravo_ee_pose", goal);
      Eigen::Isometry3d magnet = data_.oMf[model_.roleFrame("magnet")];
      magnet.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
      solver_.setSetpoint("eca_ee_pose", magnet);
      if (step % 200 == 0) {
        const bool compliant = (step / 200) % 2 == 1;
        solver_.setEnabled("bravo_ee_pose", !compliant);
        solver_.setEnabled("bravo_ee_compliant_pose", compliant);
        solver_.setEnabled("auv_velocity", !compliant);
        ++switches;
      }
    }
    Eigen::Isometry3d deformed = data_.oMf[model_.roleFrame("probe_tip")];
    deformed.translation().z() += 0.01;
    solver_.setSetpoint("bravo_ee_compliant_pose", deformed);
    if (step % 10 == 5) {
      // The other command forms the mission uses, unknown names included.
      solver_.setSetpoint("auv_heading", 0.1 * offset(rng));
      solver_.setSetpoint("auv_position", config_.vehicle_pose.translation());
      solver_.setSetpoint("auv_velocity", Eigen::Vector4d(-0.1, 0.0, 0.0, 0.0));
      solver_.setFeedForward("bravo_ee_compliant_pose", no_feed_forward);
      solver_.setEnabled("no_such_task", true);
      solver_.report("bravo_ee_pose");
    }
    ASSERT_EQ(tick(), SolveStatus::kOk);
    passes_above_one += solver_.passes() > 1 ? 1 : 0;
    testing::integrate(model_, config_, solver_.zeta(), 0.01);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GE(switches, 10);
  // The run did exercise the set task: rows entered, and combinations were searched.
  EXPECT_GT(solver_.report("joint_limits")->activations, activations_before + 5);
  EXPECT_GT(passes_above_one, 10);
}

}  // namespace
}  // namespace uvms
