// The solver driving the kinematic model of the Girona1000: the robot does
// exactly what zeta says (tp_test_support.hpp integrate), ticked at 100 Hz
// by a manual clock, with mission-like commands between ticks.

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "libuvms/common/clock.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/tp/heading_task.hpp"
#include "libuvms/tp/joint_limit_task.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

using testing::Configuration;
using testing::girona1000;
using testing::idOf;
using Twist = Eigen::Matrix<double, 6, 1>;

constexpr double kDt = 0.01;

/// Ticks the solver on the kinematic model.
class Loop {
 public:
  Loop(const TaskHierarchy& hierarchy, const Configuration& start)
      : model_(girona1000()), solver_(model_, hierarchy), data_(model_), config_(start) {
    update();
  }

  SolveStatus step() {
    update();
    const Twist nu = solver_.zeta().head<6>();  // the kinematic vehicle does what it was told
    const SolveStatus status = solver_.solve(data_, nu, clock_.now());
    testing::integrate(model_, config_, solver_.zeta(), kDt);
    clock_.advance(kDt);
    return status;
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds / kDt); ++i) {
      ASSERT_EQ(step(), SolveStatus::kOk);
    }
    update();
  }
  void update() { forwardKinematics(model_, data_, config_.vehicle_pose, config_.q); }

  const Model& model_;
  TaskPrioritySolver solver_;
  Data data_;
  Configuration config_;
  ManualClock clock_;
};

Configuration perturbed(const Model& model, Configuration c, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  c.vehicle_pose.translation() += 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.vehicle_pose.linear() =
      Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d::UnitZ()) * c.vehicle_pose.linear();
  for (const Joint& joint : model.joints) {
    if (joint.zeta_index >= 0) {
      c.q[joint.q_index] =
          std::clamp(c.q[joint.q_index] + 0.3 * u(rng), joint.lower + 0.2, joint.upper - 0.2);
    }
  }
  return c;
}

// Mission-like starts: the vehicle within 0.3 m and 0.2 rad of its station
// (the arm tasks are enabled once it is there), every joint up to 0.3 rad
// away. With the default projected residual every task reaches its
// tolerance. (Post-projection is not held to this: with the vehicle taken by
// the higher tasks, its per-task inverse spreads an arm task's correction
// over vehicle columns that the projection then removes, so lower arm tasks
// crawl or, for the 4-joint ECA on a 6-D pose, stall; see
// priority_recursion.hpp.)
TEST(SolverClosedLoop, CompatibleTasksConvergeFromRandomStarts) {
  const Model& model = girona1000();
  const TaskHierarchy hierarchy = loadTaskHierarchy(model, testing::defaultHierarchyPath());
  ASSERT_EQ(hierarchy.options().recursion, Recursion::kProjectedResidual);
  std::mt19937 rng(31);
  for (int trial = 0; trial < 10; ++trial) {
    // Setpoints from a random level configuration: all of them can be met at once.
    const Configuration target = testing::randomLevelConfiguration(model, rng, 0.35);
    Data goal(model);
    forwardKinematics(model, goal, target.vehicle_pose, target.q);
    Loop loop(hierarchy, perturbed(model, target, rng));
    TaskPrioritySolver& s = loop.solver_;
    ASSERT_EQ(s.setSetpoint(idOf(s, "auv_position"), Eigen::Vector3d(goal.oMf[0].translation())),
              CommandResult::kOk);
    ASSERT_EQ(s.setSetpoint(idOf(s, "auv_heading"), heading(goal.oMf[0].linear())),
              CommandResult::kOk);
    ASSERT_EQ(s.setSetpoint(idOf(s, "eca_ee_pose"), goal.oMf[model.roleFrame("magnet")]),
              CommandResult::kOk);
    const Eigen::Isometry3d tip = goal.oMf[model.roleFrame("probe_tip")];
    ASSERT_EQ(s.setSetpoint(idOf(s, "bravo_ee_pose"), tip), CommandResult::kOk);
    ASSERT_EQ(s.setSetpoint(idOf(s, "bravo_ee_compliant_pose"), tip), CommandResult::kOk);
    for (const char* task : {"eca_ee_pose", "bravo_ee_pose", "bravo_ee_compliant_pose"}) {
      EXPECT_EQ(s.setEnabled(idOf(s, task), true), CommandResult::kOk);
    }
    s.completeTransitions();
    loop.run(60.0);
    ASSERT_EQ(loop.step(), SolveStatus::kOk);
    for (const char* task : {"auv_position", "auv_heading", "eca_ee_pose", "bravo_ee_pose",
                             "bravo_ee_compliant_pose"}) {
      const TaskReport& r = s.report(idOf(s, task));
      EXPECT_TRUE(r.within_tolerance)
          << "trial " << trial << " " << task << " error " << r.error.transpose();
    }
  }
}

TEST(SolverClosedLoop, WithConflictingTasksTheHigherOneWins) {
  const Model& model = girona1000();
  std::mt19937 rng(8);
  const Configuration start = testing::randomLevelConfiguration(model, rng, 0.35);
  Data data(model);
  forwardKinematics(model, data, start.vehicle_pose, start.q);
  const Eigen::Vector3d station = data.oMf[0].translation();
  // 3 m beyond the vehicle's station: the Bravo (reach < 1 m) cannot get there
  // unless the vehicle leaves its station.
  const Eigen::Vector3d far_point = data.oMf[model.roleFrame("probe_tip")].translation() +
                                    start.vehicle_pose.linear() * Eigen::Vector3d(3.0, 0.0, 0.0);
  const std::string auv =
      "  - {name: auv_position, type: pose, frame: base_link, components: position,\n"
      "     enabled: true, gain: 0.5, position_tolerance: 0.1, max_linear_velocity: 0.5}\n";
  const std::string tip =
      "  - {name: tip, type: pose, frame: bravo_probe_tip, components: position,\n"
      "     enabled: true, gain: 1.0, position_tolerance: 0.01, max_linear_velocity: 0.2}\n";
  for (const bool vehicle_first : {true, false}) {
    const TaskHierarchy hierarchy =
        testing::hierarchyFromTasks(vehicle_first ? auv + tip : tip + auv);
    Loop loop(hierarchy, start);
    EXPECT_EQ(loop.solver_.setSetpoint(idOf(loop.solver_, "auv_position"), station),
              CommandResult::kOk);
    EXPECT_EQ(loop.solver_.setSetpoint(idOf(loop.solver_, "tip"), far_point), CommandResult::kOk);
    loop.run(40.0);
    ASSERT_EQ(loop.step(), SolveStatus::kOk);
    const TaskReport& vehicle = loop.solver_.report(idOf(loop.solver_, "auv_position"));
    const TaskReport& arm = loop.solver_.report(idOf(loop.solver_, "tip"));
    if (vehicle_first) {
      EXPECT_TRUE(vehicle.within_tolerance) << vehicle.error.transpose();
      EXPECT_GT(arm.error_norm, 2.0);
    } else {
      EXPECT_TRUE(arm.within_tolerance) << arm.error.transpose();
      EXPECT_GT(vehicle.error_norm, 2.0);
    }
  }
}

TEST(SolverClosedLoop, JointLimitsHoldThroughTenThousandStepsOfRandomGoals) {
  const Model& model = girona1000();
  const TaskHierarchy hierarchy = loadTaskHierarchy(model, testing::defaultHierarchyPath());
  std::mt19937 rng(12);
  Loop loop(hierarchy, testing::randomLevelConfiguration(model, rng, 0.2));
  TaskPrioritySolver& s = loop.solver_;
  EXPECT_EQ(s.setEnabled(idOf(s, "eca_ee_pose"), true), CommandResult::kOk);
  EXPECT_EQ(s.setEnabled(idOf(s, "bravo_ee_pose"), true), CommandResult::kOk);
  s.completeTransitions();
  std::uniform_real_distribution<double> box(-1.5, 1.5);
  const JointLimitTask& limits = static_cast<const JointLimitTask&>(hierarchy.task(0));
  double closest = 1e9;
  int segments = 0, max_passes = 0, rapid = 0;
  std::array<bool, 10> was{};
  std::array<int, 10> released;
  released.fill(-1000);
  for (int step = 0; step < 10000; ++step) {
    if (step % 200 == 0) {
      // Goals anywhere in a 3 m box around the vehicle: most are out of reach.
      loop.update();
      const Eigen::Isometry3d& body = loop.data_.oMf[0];
      for (const char* task : {"eca_ee_pose", "bravo_ee_pose"}) {
        Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
        goal.translation() = body * Eigen::Vector3d(box(rng), box(rng), box(rng));
        goal.linear() = testing::randomQuaternion(rng).toRotationMatrix();
        ASSERT_EQ(s.setSetpoint(idOf(s, task), goal), CommandResult::kOk);
      }
      ++segments;
    }
    ASSERT_EQ(loop.step(), SolveStatus::kOk);
    max_passes = std::max(max_passes, s.passes());
    for (std::size_t r = 0; r < was.size(); ++r) {
      const bool applied = s.report(idOf(s, "joint_limits")).applied[r];
      if (applied && !was[r] && step - released[r] <= 10) {
        ++rapid;
      }
      if (!applied && was[r]) {
        released[r] = step;
      }
      was[r] = applied;
    }
    for (int j : limits.joints()) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double q = loop.config_.q[joint.q_index];
      ASSERT_GE(q, joint.lower) << joint.name << " step " << step;
      ASSERT_LE(q, joint.upper) << joint.name << " step " << step;
      closest = std::min({closest, q - joint.lower, joint.upper - q});
    }
  }
  // No chattering: at most two rows enter the hierarchy per new goal, and a
  // row hardly ever re-enters within 0.1 s of leaving (a row flipping every
  // tick would do so thousands of times).
  const int activations = s.report(idOf(s, "joint_limits")).activations;
  EXPECT_GT(activations, 0);
  EXPECT_LE(activations, 2 * segments);
  EXPECT_LE(rapid, 2);
  // Joints stop within about one tick of entering the 0.1 rad band (0.5 rad/s x 10 ms).
  EXPECT_GT(closest, 0.1 - 0.5 * kDt - 1e-9);
  // The activation is linear: at most one pass per watched joint, plus one.
  EXPECT_LE(max_passes, limits.dimension() + 1);
}

// Sweeps Bravo joint 3 through the elbow singularity near 1.1 rad (the arm
// Jacobian's smallest singular value drops to ~1e-3 there) with a fixed
// request of the Bravo pose task; the vehicle tasks hold the vehicle.
struct Sweep {
  std::vector<Eigen::VectorXd> raw;  // zeta before the final scaling
  double largest_reference = 0.0;    // max |sigma_dot_ref| of the pose task
  bool damped = false;
};

Sweep sweepElbow(double threshold, int samples) {
  const Model& model = girona1000();
  const std::string damping = std::to_string(threshold);
  const TaskHierarchy hierarchy = parseTaskHierarchy(
      model,
      ConfigNode::parse(
          "solver: {recursion: projected_residual, singular_value_threshold: " + damping +
              ", max_damping: " + damping +
              ", ramp_time: 0, max_running_transitions: 2}\n"
              "vehicle_velocity_limits: {surge: 0.5, sway: 0.25, heave: 0.4, roll: 0, pitch: 0.1, "
              "yaw: 0.3}\n"
              "tasks:\n"
              "  - {name: position, type: pose, frame: base_link, components: position,\n"
              "     enabled: true, gain: 0.5, position_tolerance: 0.1, max_linear_velocity: 0.5}\n"
              "  - {name: heading, type: heading, frame: base_link, enabled: true, gain: 0.5,\n"
              "     tolerance: 0.05, max_angular_velocity: 0.3}\n"
              "  - {name: tip, type: pose, frame: bravo_probe_tip, enabled: true, gain: 1.0,\n"
              "     position_tolerance: 0.01, orientation_tolerance: 0.05,\n"
              "     max_linear_velocity: 0.2, max_angular_velocity: 0.5}\n",
          "sweep.yaml"));
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  const double bravo[6] = {0.3, 0.5, 0.9, 0.3, -1.0, 0.2};
  for (int j = 0; j < 6; ++j) {
    q[4 + j] = bravo[j];
  }
  Sweep sweep;
  for (int i = 0; i <= samples; ++i) {
    q[6] = 0.9 + 0.4 * i / samples;
    forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
    TaskPrioritySolver solver(model, hierarchy);
    Eigen::Isometry3d goal = data.oMf[model.roleFrame("probe_tip")];
    goal.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
    goal.linear() = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) * goal.linear();
    EXPECT_EQ(solver.setSetpoint(idOf(solver, "tip"), goal), CommandResult::kOk);
    EXPECT_EQ(solver.solve(data, Twist::Zero(), 0.0), SolveStatus::kOk);
    sweep.raw.emplace_back(solver.zeta() / solver.scale());
    sweep.largest_reference =
        std::max(sweep.largest_reference, solver.report(TaskId(2)).sigma_dot_ref.norm());
    sweep.damped = sweep.damped || solver.report(TaskId(2)).conditioning.damped;
  }
  return sweep;
}

double largestStep(const Sweep& sweep) {
  double step = 0.0;
  for (std::size_t i = 1; i < sweep.raw.size(); ++i) {
    step = std::max(step, (sweep.raw[i] - sweep.raw[i - 1]).norm());
  }
  return step;
}

TEST(SolverClosedLoop, SingularArmConfigurationsGiveBoundedContinuousVelocities) {
  const Sweep coarse = sweepElbow(0.05, 400);
  const Sweep fine = sweepElbow(0.05, 800);
  ASSERT_TRUE(coarse.damped);  // the sweep does cross the damped region
  // The vehicle tasks ask for nothing (setpoint = current), so zeta is the
  // pose task's (J N)^# sigma_dot_ref, and |(J N)^#| <= 1/eps = 20.
  double largest = 0.0;
  for (const Eigen::VectorXd& zeta : fine.raw) {
    ASSERT_TRUE(zeta.allFinite());
    largest = std::max(largest, zeta.norm());
  }
  EXPECT_LE(largest, 20.0 * fine.largest_reference + 1e-9);
  // Continuous: halving the sample spacing halves the largest step between
  // neighbours (a jump would not shrink).
  EXPECT_LT(largestStep(fine), 0.6 * largestStep(coarse));
  // Without damping worth the name the same sweep asks for far more.
  const Sweep undamped = sweepElbow(1e-5, 800);
  double undamped_largest = 0.0;
  for (const Eigen::VectorXd& zeta : undamped.raw) {
    undamped_largest = std::max(undamped_largest, zeta.norm());
  }
  EXPECT_GT(undamped_largest, 5.0 * largest);
}

// What the mission does at 10 Hz: enable and disable tasks, and swap the
// Bravo pose task for the compliant one, at a frozen configuration, so
// that only the transitions change zeta. Returns the largest change of zeta
// between two ticks, each component divided by its velocity limit.
double largestSwitchingStep(double ramp_time, double dt) {
  const Model& model = girona1000();
  ConfigNode root = ConfigNode::loadFile(testing::defaultHierarchyPath());
  YAML::Node yaml = YAML::Clone(root.yaml());
  yaml["solver"]["ramp_time"] = ramp_time;
  const TaskHierarchy hierarchy =
      parseTaskHierarchy(model, ConfigNode(yaml, testing::defaultHierarchyPath()));
  std::mt19937 rng(5);
  const Configuration c = testing::randomLevelConfiguration(model, rng, 0.3);
  Data data(model);
  forwardKinematics(model, data, c.vehicle_pose, c.q);
  TaskPrioritySolver s(model, hierarchy);
  EXPECT_EQ(s.setEnabled(idOf(s, "joint_limits"), false),
            CommandResult::kOk);  // its rows enter at once, by design
  const Eigen::Isometry3d& body = data.oMf[0];
  EXPECT_EQ(s.setSetpoint(idOf(s, "auv_position"),
                          Eigen::Vector3d(body * Eigen::Vector3d(0.3, -0.2, 0.1))),
            CommandResult::kOk);
  EXPECT_EQ(s.setSetpoint(idOf(s, "auv_heading"), heading(body.linear()) + 0.2),
            CommandResult::kOk);
  EXPECT_EQ(s.setSetpoint(idOf(s, "auv_velocity"), Eigen::Vector4d(0.1, 0.0, 0.0, 0.05)),
            CommandResult::kOk);
  const auto moved = [](Eigen::Isometry3d pose, const Eigen::Vector3d& by, double turn) {
    pose.translation() += by;
    pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * pose.linear();
    return pose;
  };
  const Eigen::Isometry3d tip = data.oMf[model.roleFrame("probe_tip")];
  EXPECT_EQ(s.setSetpoint(idOf(s, "eca_ee_pose"),
                          moved(data.oMf[model.roleFrame("magnet")], {0.05, 0, 0}, 0.1)),
            CommandResult::kOk);
  EXPECT_EQ(s.setSetpoint(idOf(s, "bravo_ee_pose"), moved(tip, {0.1, 0, 0}, 0.0)),
            CommandResult::kOk);
  EXPECT_EQ(s.setSetpoint(idOf(s, "bravo_ee_compliant_pose"), moved(tip, {0, 0.05, 0.02}, 0.1)),
            CommandResult::kOk);
  const char* toggled[] = {"auv_position", "auv_heading", "auv_velocity", "eca_ee_pose"};
  const VelocityVector& limits = hierarchy.velocityLimits();
  std::uniform_int_distribution<int> pick(0, 3);
  std::bernoulli_distribution toggle(0.3);
  bool compliant = false;
  double largest = 0.0;
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(model.nv);
  const int ticks_per_command = static_cast<int>(std::lround(0.1 / dt));
  for (int tick = 0; tick < static_cast<int>(std::lround(30.0 / dt)); ++tick) {
    if (tick % ticks_per_command == 0) {
      const int command = tick / ticks_per_command;
      if (command % 10 == 5) {
        compliant = !compliant;
        EXPECT_EQ(s.setEnabled(idOf(s, "bravo_ee_pose"), !compliant), CommandResult::kOk);
        EXPECT_EQ(s.setEnabled(idOf(s, "bravo_ee_compliant_pose"), compliant), CommandResult::kOk);
      } else if (toggle(rng)) {
        const char* task = toggled[pick(rng)];
        EXPECT_EQ(s.setEnabled(idOf(s, task), !s.report(idOf(s, task)).enabled),
                  CommandResult::kOk);
      }
    }
    EXPECT_EQ(s.solve(data, Twist::Zero(), tick * dt), SolveStatus::kOk);
    const Eigen::VectorXd& zeta = s.zeta();
    for (int i = 0; i < model.nv; ++i) {
      EXPECT_TRUE(std::isfinite(zeta[i]));
      EXPECT_LE(std::abs(zeta[i]), limits[i] * (1 + 1e-12));
      if (tick > 0 && std::isfinite(limits[i])) {
        largest = std::max(largest, std::abs(zeta[i] - previous[i]) / limits[i]);
      }
    }
    previous = zeta;
  }
  return largest;
}

// Bound: with a transition t running, zeta = w_t A + (1 - w_t) B with A and
// B convex blends of solutions inside the limits, so one tick moves a
// component by at most 2 limit_i dw_t; smoothstep's slope is at most 1.5 / T,
// so dw_t <= 0.015 per 10 ms tick of a 1 s ramp, and two transitions run at
// most (max_running_transitions): 0.06 of a limit per tick.
TEST(SolverClosedLoop, SwitchingTasksNeverStepsTheVelocities) {
  const double coarse = largestSwitchingStep(1.0, 0.01);
  EXPECT_LE(coarse, 0.06);
  // Continuous in time: halving the tick halves the largest change.
  EXPECT_LE(largestSwitchingStep(1.0, 0.005), 0.6 * coarse);
  // The same commands without transitions do step.
  EXPECT_GT(largestSwitchingStep(0.0, 0.01), 0.5);
}

// A mission-like run on the moving robot: goals every second (many out of
// reach), task switches and swaps at 10 Hz, the compliant setpoint written
// every tick, joint limits on. Every tick: no NaN, inside the velocity
// limits, no joint past a hard limit, roll and pitch untouched.
TEST(SolverClosedLoop, RandomCommandsGiveNoNaNAndStayInsideTheLimits) {
  const Model& model = girona1000();
  const TaskHierarchy hierarchy = loadTaskHierarchy(model, testing::defaultHierarchyPath());
  std::mt19937 rng(21);
  Loop loop(hierarchy, testing::randomLevelConfiguration(model, rng, 0.2));
  TaskPrioritySolver& s = loop.solver_;
  const char* toggled[] = {"auv_position", "auv_heading",   "auv_velocity",
                           "eca_ee_pose",  "bravo_ee_pose", "bravo_ee_compliant_pose"};
  std::uniform_int_distribution<int> pick(0, 5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const VelocityVector& limits = hierarchy.velocityLimits();
  for (int tick = 0; tick < 6000; ++tick) {
    loop.update();
    const Eigen::Isometry3d& body = loop.data_.oMf[0];
    if (tick % 100 == 0) {
      EXPECT_EQ(s.setSetpoint(idOf(s, "auv_position"),
                              Eigen::Vector3d(body * Eigen::Vector3d(u(rng), u(rng), u(rng)))),
                CommandResult::kOk);
      EXPECT_EQ(s.setSetpoint(idOf(s, "auv_heading"), heading(body.linear()) + u(rng)),
                CommandResult::kOk);
      EXPECT_EQ(s.setSetpoint(idOf(s, "auv_velocity"),
                              Eigen::Vector4d(0.2 * u(rng), 0.1 * u(rng), 0.0, 0.1 * u(rng))),
                CommandResult::kOk);
      for (const char* task : {"eca_ee_pose", "bravo_ee_pose"}) {
        Eigen::Isometry3d goal(testing::randomQuaternion(rng));
        goal.translation() = body * Eigen::Vector3d(u(rng), u(rng), u(rng));
        EXPECT_EQ(s.setSetpoint(idOf(s, task), goal), CommandResult::kOk);
      }
    }
    if (tick % 10 == 0 && std::bernoulli_distribution(0.3)(rng)) {
      const char* task = toggled[pick(rng)];
      EXPECT_EQ(s.setEnabled(idOf(s, task), !s.report(idOf(s, task)).enabled), CommandResult::kOk);
    }
    Eigen::Isometry3d deformed = loop.data_.oMf[model.roleFrame("probe_tip")];
    deformed.translation() += Eigen::Vector3d(0.0, 0.0, 0.02 * u(rng));
    EXPECT_EQ(s.setSetpoint(idOf(s, "bravo_ee_compliant_pose"), deformed), CommandResult::kOk);
    ASSERT_EQ(loop.step(), SolveStatus::kOk);
    const Eigen::VectorXd& zeta = s.zeta();
    ASSERT_TRUE(zeta.allFinite()) << tick;
    for (int i = 0; i < model.nv; ++i) {
      ASSERT_LE(std::abs(zeta[i]), limits[i] * (1 + 1e-12)) << tick << " " << i;
    }
    ASSERT_EQ(zeta[kRoll], 0.0);
    ASSERT_EQ(zeta[kPitch], 0.0);
    for (const Joint& joint : model.joints) {
      if (joint.zeta_index >= 0) {
        ASSERT_GE(loop.config_.q[joint.q_index], joint.lower) << joint.name << " " << tick;
        ASSERT_LE(loop.config_.q[joint.q_index], joint.upper) << joint.name << " " << tick;
      }
    }
  }
}
}  // namespace
}  // namespace uvms
