#pragma once

// The task-priority stage of the control tick (libuvms/tp): during a touch
// the admittance's compliant frame becomes the setpoint (and its velocity
// the feed-forward) of the compliant pose task, then the hierarchy is
// solved into zeta.

#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_priority_solver.hpp"
#include "libuvms/vehicle/vehicle_dofs.hpp"
#include "mission/runtime/contact_stage.hpp"
#include "mission/runtime/runtime_config.hpp"

namespace uvms::mission {

/// What the TP stage reads.
struct TaskPriorityInput {
  const Data* kinematics = nullptr;  ///< forward kinematics of this tick
  const ContactOutput* contact = nullptr;
  Vector6d vehicle_velocity = Vector6d::Zero();  ///< measured body twist
  double now = 0.0;                              ///< [s]
};

/// The tasks the runtime itself addresses, resolved once (RuntimeRoles).
struct TaskRoles {
  uvms::TaskId vehicle_position;
  uvms::TaskId vehicle_heading;
  uvms::TaskId vehicle_velocity;
  uvms::TaskId probe_pose;
  uvms::TaskId probe_compliant_pose;
};

/// The task hierarchy and its solver.
class TaskPriorityStage {
 public:
  /// Loads the hierarchy and resolves the roles (ConfigError at the role's
  /// YAML node when the hierarchy lacks the task). `model` must outlive it.
  TaskPriorityStage(const Model& model, const RuntimeConfig& config);

  /// Solves; zeta is solver().zeta(). Allocation-free.
  [[nodiscard]] SolveStatus update(const TaskPriorityInput& in) noexcept;

  const TaskRoles& roles() const noexcept { return roles_; }
  const TaskHierarchy& hierarchy() const noexcept { return hierarchy_; }
  TaskPrioritySolver& solver() noexcept { return solver_; }
  const TaskPrioritySolver& solver() const noexcept { return solver_; }

 private:
  TaskHierarchy hierarchy_;
  TaskPrioritySolver solver_;
  TaskRoles roles_;
};

}  // namespace uvms::mission
