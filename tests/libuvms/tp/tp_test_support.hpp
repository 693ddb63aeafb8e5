#pragma once

// Helpers shared by the task-priority suites: hierarchies from YAML text and
// a kinematic integrator (the robot does exactly what zeta says).

#include <random>
#include <string>

#include <Eigen/Geometry>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms::testing {

/// The default hierarchy file of the repository.
inline std::string defaultHierarchyPath() {
  return UVMS_SOURCE_DIR "/apps/config/girona1000_tp.yaml";
}

/// A hierarchy from a `tasks:` list (YAML text, one item per line block),
/// with the given solver section and generous vehicle limits.
inline TaskHierarchy hierarchyFromTasks(const std::string& tasks,
                                        const std::string& recursion = "projected_residual",
                                        double ramp_time = 0.0) {
  const std::string text =
      "solver: {recursion: " + recursion +
      ", singular_value_threshold: 0.05, max_damping: 0.05, ramp_time: " +
      std::to_string(ramp_time) +
      ", max_running_transitions: 2}\n"
      "vehicle_velocity_limits: {surge: 0.5, sway: 0.25, heave: 0.4, roll: 0, pitch: 0.1, yaw: "
      "0.3}\n"
      "tasks:\n" +
      tasks;
  return parseTaskHierarchy(girona1000(), ConfigNode::parse(text, "test.yaml"));
}

/// The handle of the task called `name` in the solver's hierarchy (invalid
/// when there is none, so commands with it return kUnknownTask).
inline TaskId idOf(const TaskPrioritySolver& solver, std::string_view name) {
  return solver.hierarchy().find(name);
}

/// Moves the configuration by zeta for dt seconds: the vehicle by its body
/// twist (position by R v dt, attitude by the exact rotation exp(w dt) in
/// the body frame), arm joints by qdot dt; auxiliary joints stay.
inline void integrate(const Model& model, Configuration& c, const Eigen::VectorXd& zeta,
                      double dt) {
  Eigen::Isometry3d& pose = c.vehicle_pose;
  const Eigen::Vector3d v = zeta.head<3>(), w = zeta.segment<3>(3);
  pose.translation() += pose.linear() * v * dt;
  if (w.norm() > 0.0) {
    pose.linear() =
        pose.linear() * Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix();
  }
  for (const Joint& joint : model.joints) {
    if (joint.zeta_index >= 0) {
      c.q[joint.q_index] += zeta[joint.zeta_index] * dt;
    }
  }
}

/// A level vehicle (roll = pitch = 0) at a random position and heading, with
/// every arm joint at least `clearance` inside its limits.
inline Configuration randomLevelConfiguration(const Model& model, std::mt19937& rng,
                                              double clearance) {
  std::uniform_real_distribution<double> position(-5.0, 5.0), yaw(-M_PI, M_PI);
  Configuration c;
  c.vehicle_pose =
      vehiclePose({position(rng), position(rng), position(rng)},
                  Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ())));
  c.q = Eigen::VectorXd::Zero(model.nq);
  for (const Joint& joint : model.joints) {
    if (joint.zeta_index >= 0) {
      c.q[joint.q_index] = std::uniform_real_distribution<double>(joint.lower + clearance,
                                                                  joint.upper - clearance)(rng);
    }
  }
  return c;
}

}  // namespace uvms::testing
