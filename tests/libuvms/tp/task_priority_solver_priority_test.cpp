// Priority preservation of the whole solver on the Girona1000, for both
// recursions: enabling any lower task never changes what a higher task gets
// (J_i zeta), wherever the higher tasks are well conditioned (no damping)
// and nothing saturates.

#include <array>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

using testing::girona1000;
using testing::idOf;
using Twist = Eigen::Matrix<double, 6, 1>;

// Tasks sharing the vehicle DOFs, so lower tasks really compete with higher
// ones: 3 + 1 + 3 + 3 + 1 + 3 = 14 rows for the 14 controlled DOFs, then
// two more tasks that can only get what is left (nothing or little).
const char* kCoupled =
    "  - {name: limits, type: joint_limits, enabled: true, gain: 1, activation_margin: 0.1,\n"
    "     hysteresis: 0.05, release_velocity: 0.02}\n"
    "  - {name: bravo_position, type: pose, frame: bravo_probe_tip, components: position,\n"
    "     enabled: true, gain: 1, position_tolerance: 0.01, max_linear_velocity: 10}\n"
    "  - {name: heading, type: heading, frame: base_link, enabled: true, gain: 1,\n"
    "     tolerance: 0.01, max_angular_velocity: 10}\n"
    "  - {name: eca_position, type: pose, frame: eca_magnet, components: position,\n"
    "     enabled: true, gain: 1, position_tolerance: 0.01, max_linear_velocity: 10}\n"
    "  - {name: bravo_orientation, type: pose, frame: bravo_probe_tip,\n"
    "     components: orientation, enabled: true, gain: 1, orientation_tolerance: 0.01,\n"
    "     max_angular_velocity: 10}\n"
    "  - {name: heave, type: vehicle_velocity, dofs: [heave], enabled: true, gain: 0,\n"
    "     tolerance: 0.01}\n"
    "  - {name: auv_position, type: pose, frame: base_link, components: position,\n"
    "     enabled: true, gain: 1, position_tolerance: 0.01, max_linear_velocity: 10}\n"
    "  - {name: eca_orientation, type: pose, frame: eca_magnet, components: orientation,\n"
    "     enabled: true, gain: 1, orientation_tolerance: 0.01, max_angular_velocity: 10}\n"
    "  - {name: posture, type: joint_position, enabled: true, gain: 1, tolerance: 0.01,\n"
    "     max_velocity: 10, joints: [eca_joint1, eca_joint2, eca_joint3, eca_joint4,\n"
    "     bravo_joint1, bravo_joint2, bravo_joint3, bravo_joint4, bravo_joint5, bravo_joint6]}\n";

// Small setpoint offsets keep every velocity well inside the limits.
void setSmallOffsets(TaskPrioritySolver& solver, const Model& model, const Data& data,
                     std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  const auto offset = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  const auto turned = [&](const Eigen::Matrix3d& R) {
    const Eigen::Vector3d r = offset();
    return Eigen::Matrix3d(Eigen::AngleAxisd(r.norm(), r.normalized()) * R);
  };
  const Eigen::Isometry3d& tip = data.oMf[model.roleFrame("probe_tip")];
  const Eigen::Isometry3d& magnet = data.oMf[model.roleFrame("magnet")];
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "bravo_position"),
                               Eigen::Vector3d(tip.translation() + offset())),
            CommandResult::kOk);
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "heading"), heading(data.oMf[0].linear()) + u(rng)),
            CommandResult::kOk);
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "eca_position"),
                               Eigen::Vector3d(magnet.translation() + offset())),
            CommandResult::kOk);
  Eigen::Isometry3d tip_goal = tip;
  tip_goal.linear() = turned(tip.linear());
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "bravo_orientation"), tip_goal), CommandResult::kOk);
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "heave"), Eigen::VectorXd::Constant(1, u(rng))),
            CommandResult::kOk);
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "auv_position"),
                               Eigen::Vector3d(data.oMf[0].translation() + offset())),
            CommandResult::kOk);
  Eigen::Isometry3d magnet_goal = magnet;
  magnet_goal.linear() = turned(magnet.linear());
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "eca_orientation"), magnet_goal), CommandResult::kOk);
  Eigen::VectorXd posture(10);
  for (int i = 0; i < 10; ++i) {
    posture[i] = data.q[i] + u(rng);
  }
  ASSERT_EQ(solver.setSetpoint(idOf(solver, "posture"), posture), CommandResult::kOk);
}

struct Snapshot {
  std::vector<Eigen::VectorXd> achieved;
  std::vector<bool> enabled;
  std::vector<bool> damped;
  std::vector<std::array<bool, kMaxTaskRows>> applied;
  double scale = 1.0;
};

Snapshot solveWith(TaskPrioritySolver& solver, const Data& data, const std::vector<bool>& enabled,
                   double& now) {
  const TaskHierarchy& h = solver.hierarchy();
  for (int i = 0; i < h.size(); ++i) {
    EXPECT_EQ(
        solver.setEnabled(idOf(solver, h.task(i).name()), enabled[static_cast<std::size_t>(i)]),
        CommandResult::kOk);
  }
  solver.completeTransitions();
  EXPECT_EQ(solver.solve(data, Twist::Zero(), now), SolveStatus::kOk);
  now += 0.01;
  Snapshot s;
  s.enabled = enabled;
  s.scale = solver.scale();
  for (int i = 0; i < h.size(); ++i) {
    s.achieved.emplace_back(solver.report(TaskId(i)).achieved);
    s.damped.push_back(solver.report(TaskId(i)).conditioning.damped);
    s.applied.push_back(solver.report(TaskId(i)).applied);
  }
  return s;
}

void checkPreservation(const std::string& recursion) {
  const Model& model = girona1000();
  const TaskHierarchy hierarchy = testing::hierarchyFromTasks(kCoupled, recursion);
  const int n = hierarchy.size();
  std::mt19937 rng(2024);
  Data data(model);
  int checks = 0;
  double worst = 0.0;
  double now = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    // 0.2 clearance: no joint near its activation band, so the set task stays out.
    const testing::Configuration c = testing::randomLevelConfiguration(model, rng, 0.2);
    forwardKinematics(model, data, c.vehicle_pose, c.q);
    TaskPrioritySolver solver(model, hierarchy);
    std::vector<bool> enabled(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      enabled[static_cast<std::size_t>(i)] = std::bernoulli_distribution(0.5)(rng);
    }
    const int added = std::uniform_int_distribution<int>(1, n - 1)(rng);
    enabled[static_cast<std::size_t>(added)] = false;
    // Setpoints after the enable commands: a disabled task keeps them.
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(solver.setEnabled(idOf(solver, hierarchy.task(i).name()),
                                  enabled[static_cast<std::size_t>(i)]),
                CommandResult::kOk);
    }
    setSmallOffsets(solver, model, data, rng);
    const Snapshot before = solveWith(solver, data, enabled, now);
    enabled[static_cast<std::size_t>(added)] = true;
    const Snapshot after = solveWith(solver, data, enabled, now);
    if (before.scale < 1.0 || after.scale < 1.0) {
      continue;
    }
    for (int i = 0; i < added; ++i) {
      if (!before.enabled[static_cast<std::size_t>(i)]) {
        continue;
      }
      bool conditioned = true;
      for (int k = 0; k <= i; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        conditioned =
            conditioned && !(before.enabled[kk] && (before.damped[kk] || after.damped[kk]));
      }
      if (!conditioned) {
        continue;
      }
      const auto ii = static_cast<std::size_t>(i);
      Eigen::VectorXd difference = after.achieved[ii] - before.achieved[ii];
      if (hierarchy.task(i).type() == TaskType::kJointLimits) {
        // A set task is in the hierarchy only through its applied rows; the
        // others are joints left free.
        for (int r = 0; r < difference.size(); ++r) {
          const auto rr = static_cast<std::size_t>(r);
          if (!(before.applied[ii][rr] && after.applied[ii][rr])) {
            difference[r] = 0.0;
          }
        }
      }
      const double change = difference.size() > 0 ? difference.cwiseAbs().maxCoeff() : 0.0;
      worst = std::max(worst, change);
      EXPECT_LE(change, 1e-9) << recursion << " trial " << trial << ": enabling "
                              << hierarchy.task(added).name() << " changed "
                              << hierarchy.task(i).name();
      ++checks;
    }
  }
  // Enough well-conditioned, unsaturated pairs were compared for the test to mean something.
  EXPECT_GT(checks, 200) << recursion;
  ::testing::Test::RecordProperty(recursion + "_checks", checks);
  std::ostringstream worst_text;
  worst_text << worst;
  ::testing::Test::RecordProperty(recursion + "_worst_change", worst_text.str());
}

TEST(SolverPriority, LowerTasksNeverChangeHigherOnesProjectedResidual) {
  checkPreservation("projected_residual");
}

TEST(SolverPriority, LowerTasksNeverChangeHigherOnesPostProjection) {
  checkPreservation("post_projection");
}

// Where the recursions differ on the real robot: a lower task that is
// feasible in what the higher ones leave (here the heading under the Bravo
// tip position, 1 + 3 rows for 14 DOFs) is met exactly by the projected
// residual, and only approximately by post-projection, which does not
// compensate the higher task's motion along the lower task's rows (the tip
// position task turns the vehicle too).
TEST(SolverPriority, OnlyProjectedResidualMeetsAFeasibleLowerTaskExactly) {
  const Model& model = girona1000();
  const std::string tasks =
      "  - {name: bravo_position, type: pose, frame: bravo_probe_tip, components: position,\n"
      "     enabled: true, gain: 1, position_tolerance: 0.01, max_linear_velocity: 10}\n"
      "  - {name: heading, type: heading, frame: base_link, enabled: true, gain: 1,\n"
      "     tolerance: 0.01, max_angular_velocity: 10}\n";
  const TaskHierarchy residual = testing::hierarchyFromTasks(tasks, "projected_residual");
  const TaskHierarchy post = testing::hierarchyFromTasks(tasks, "post_projection");
  std::mt19937 rng(77);
  Data data(model);
  int differing = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const testing::Configuration c = testing::randomLevelConfiguration(model, rng, 0.2);
    forwardKinematics(model, data, c.vehicle_pose, c.q);
    const Eigen::Vector3d goal =
        data.oMf[model.roleFrame("probe_tip")].translation() + Eigen::Vector3d(0.02, -0.01, 0.01);
    const double goal_heading = heading(data.oMf[0].linear()) + 0.05;
    TaskPrioritySolver a(model, residual), b(model, post);
    for (TaskPrioritySolver* s : {&a, &b}) {
      EXPECT_EQ(s->setSetpoint(idOf(*s, "bravo_position"), goal), CommandResult::kOk);
      EXPECT_EQ(s->setSetpoint(idOf(*s, "heading"), goal_heading), CommandResult::kOk);
      ASSERT_EQ(s->solve(data, Twist::Zero(), 0.0), SolveStatus::kOk);
      ASSERT_EQ(s->scale(), 1.0);
      // The top task is met exactly by both.
      EXPECT_LT((s->report(TaskId(0)).achieved - s->report(TaskId(0)).sigma_dot_ref).norm(), 1e-9);
    }
    EXPECT_NEAR(a.report(TaskId(1)).achieved[0], a.report(TaskId(1)).sigma_dot_ref[0], 1e-9);
    if (std::abs(b.report(TaskId(1)).achieved[0] - b.report(TaskId(1)).sigma_dot_ref[0]) > 1e-4) {
      ++differing;
    }
  }
  EXPECT_GE(differing, 18);
}

}  // namespace
}  // namespace uvms
