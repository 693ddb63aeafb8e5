#pragma once

// The task hierarchy: the ordered tasks and the solver settings, built once
// from YAML and the const Model and never modified (the "Model" half of the
// task-priority solver; TaskPrioritySolver is the workspace).
//
// File layout (apps/config/girona1000_tp.yaml is the default, Table 1):
//
//   solver:
//     recursion: projected_residual     # or post_projection (Chiaverini 1997)
//     singular_value_threshold: 0.05    # eps of the damping rule
//     max_damping: 0.05                 # lambda_max of the damping rule
//     ramp_time: 1.0                    # [s] default enable/disable transition
//     max_running_transitions: 2        # switch commands blended at once (2^n passes)
//   vehicle_velocity_limits: {surge: .., sway: .., heave: .., roll: .., pitch: .., yaw: ..}
//   tasks:                              # highest priority first
//     - {name: .., type: joint_limits | pose | heading | vehicle_velocity |
//        joint_position, enabled: true|false, gain: K or [K1, ..], ...}
//
// Every problem (unknown key or frame or joint, wrong type, out of range,
// duplicate name) is a uvms::ConfigError naming file, line and key.
//
// Users resolve the tasks they command by name once, at construction, into
// TaskIds (find, or require to make a missing task a load error).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "libuvms/common/assert.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/damped_pseudo_inverse.hpp"
#include "libuvms/tp/priority_recursion.hpp"
#include "libuvms/tp/task.hpp"
#include "libuvms/tp/task_id.hpp"
#include "libuvms/tp/task_transition.hpp"

namespace uvms {

/// The `solver:` section.
struct SolverOptions {
  Recursion recursion = Recursion::kProjectedResidual;
  DampingRule damping;
  /// Transitions blended at once (2^n solutions); a command beyond this
  /// waits for a running transition to finish.
  int max_running_transitions = 2;
};

/// Ordered tasks (index 0 = highest priority) and solver settings.
class TaskHierarchy {
 public:
  /// Throws std::invalid_argument beyond kMaxVelocities columns or kMaxTasks
  /// tasks, or when `velocity_limits` is not one per zeta column. `source`
  /// (the file the tasks came from) names the hierarchy in require()'s errors.
  TaskHierarchy(const Model& model, const SolverOptions& options,
                const VelocityVector& velocity_limits, std::vector<std::unique_ptr<Task>> tasks,
                std::string source = "the task hierarchy");

  const SolverOptions& options() const noexcept { return options_; }
  int size() const noexcept { return static_cast<int>(tasks_.size()); }
  /// The task at `priority` (0 = highest), 0 <= priority < size().
  const Task& task(int priority) const noexcept {
    UVMS_ASSERT(priority >= 0 && priority < size());
    return *tasks_[static_cast<std::size_t>(priority)];
  }
  /// The task `id` names (a valid id of this hierarchy).
  const Task& task(TaskId id) const noexcept { return task(id.priority()); }
  /// The task called `name`; an invalid TaskId when there is none.
  TaskId find(std::string_view name) const noexcept;
  /// The task called `name`; throws ConfigError "<where>: no task '<name>'
  /// in <source> (tasks: ...)" when there is none. For names a program
  /// needs: resolved when it is built, so a renamed task fails at load.
  TaskId require(std::string_view name, std::string_view where) const;
  /// The task named by the string value of `node`; throws ConfigError with
  /// the node's file, line and key when there is none.
  TaskId require(const ConfigNode& node) const;
  /// The file the tasks came from (or the constructor's `source`).
  const std::string& source() const noexcept { return source_; }
  /// |zeta_i| limit per zeta column: vehicle from the YAML, joints from the
  /// model; +inf for vehicle DOFs the solver does not control.
  const VelocityVector& velocityLimits() const noexcept { return velocity_limits_; }
  /// Zeta columns the solver may use (false: uncontrolled vehicle DOFs).
  const std::vector<bool>& controlledColumns() const noexcept { return controlled_; }
  int nv() const noexcept { return static_cast<int>(controlled_.size()); }

 private:
  /// "no task '<name>' in <source> (tasks: ...)".
  std::string missing(std::string_view name) const;

  SolverOptions options_;
  VelocityVector velocity_limits_;
  std::vector<bool> controlled_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::string source_;
};

/// Reads a hierarchy file for `model`; throws uvms::ConfigError.
TaskHierarchy loadTaskHierarchy(const Model& model, const std::string& path);
/// Same from an already parsed document.
TaskHierarchy parseTaskHierarchy(const Model& model, const ConfigNode& root);

/// YAML spelling of a recursion ("projected_residual", "post_projection").
const char* toString(Recursion recursion) noexcept;
/// YAML spelling of a task type ("pose", "heading", ...).
const char* toString(TaskType type) noexcept;

}  // namespace uvms
