#pragma once

// A task of the task-priority hierarchy: a function sigma of the robot's
// configuration with a Jacobian J (sigma_dot = J zeta), a setpoint sigma_d,
// and a reference task velocity
//
//   sigma_dot_ref = saturate(K (sigma_d - sigma) + sigma_dot_ff)
//
// with per-component gains K and a feed-forward sigma_dot_ff (zero unless
// set). Each task type (pose_task.hpp, heading_task.hpp, ...) defines sigma,
// J, the error, the saturation and the tolerance. Task objects are immutable
// configuration; what changes at runtime (setpoint, feed-forward) lives in a
// TaskSetpoint owned by the solver's workspace.

#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "libuvms/common/nodiscard.hpp"
#include "libuvms/kinematics/jacobian.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/tp_matrices.hpp"

namespace uvms {

/// The kinds of task of Table 1 and their relatives.
enum class TaskType { kPose, kHeading, kVehicleVelocity, kJointPosition, kJointLimits };

/// Outcome of a runtime command (enable, setpoint, feed-forward).
enum class UVMS_NODISCARD CommandResult {
  kOk,
  kUnknownTask,        ///< the TaskId names no task of the hierarchy
  kWrongSetpointKind,  ///< e.g. a pose given to a heading task
  kWrongSize,          ///< vector of the wrong length for the task
  kNotFinite,          ///< NaN or infinity in the value
  kNotRotation,        ///< a pose whose linear part is not a rotation
};

/// Human-readable name of a CommandResult (static storage).
const char* toString(CommandResult result) noexcept;

/// What a task reads each tick: the model and its kinematics (after
/// forwardKinematics), and the measured vehicle body twist.
struct TaskContext {
  const Model& model;
  const Data& kinematics;
  const Eigen::Matrix<double, 6, 1>& vehicle_velocity;
};

/// A task's runtime setpoint and feed-forward.
struct TaskSetpoint {
  /// False until a setpoint is given; a task without one holds the value it
  /// has when it becomes enabled (see TaskPrioritySolver).
  bool set = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< pose-valued tasks, NED
  TaskVector value;        ///< vector-valued tasks (size: the task's dimension)
  TaskVector feedforward;  ///< sigma_dot_ff (size: the task's dimension)
};

/// A task's quantities at the current configuration, written by evaluate().
struct TaskEvaluation {
  explicit TaskEvaluation(int nv) : frame_jacobian(6, nv) {}
  Jacobian frame_jacobian;  ///< scratch for frame-based tasks
  TaskMatrix jacobian;      ///< J: dimension x nv
  TaskVector error;         ///< sigma_d - sigma
  TaskVector sigma_dot_ref;
  bool within_tolerance = false;
};

/// Base of every task: name, dimension, gains, transition time, start state.
class Task {
 public:
  /// What every task has, read from its YAML entry.
  struct Common {
    std::string name;
    int dimension = 0;
    TaskVector gain;         ///< K, one per row, >= 0
    double ramp_time = 0.0;  ///< [s] enable/disable transition
    bool enabled = false;    ///< state at start-up
  };

  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const noexcept { return common_.name; }
  TaskType type() const noexcept { return type_; }
  /// Rows of J (set tasks: every joint they watch).
  int dimension() const noexcept { return common_.dimension; }
  const TaskVector& gain() const noexcept { return common_.gain; }
  double rampTime() const noexcept { return common_.ramp_time; }
  bool enabledAtStart() const noexcept { return common_.enabled; }

  /// Stores a pose setpoint (NED); kWrongSetpointKind unless the task takes one.
  [[nodiscard]] virtual CommandResult setPose(const Eigen::Isometry3d& pose,
                                              TaskSetpoint& setpoint) const noexcept;
  /// Stores a vector setpoint; kWrongSetpointKind unless the task takes one.
  [[nodiscard]] virtual CommandResult setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                                TaskSetpoint& setpoint) const noexcept;
  /// Stores the feed-forward sigma_dot_ff (size: dimension()).
  [[nodiscard]] CommandResult setFeedForward(const Eigen::Ref<const Eigen::VectorXd>& value,
                                             TaskSetpoint& setpoint) const noexcept;
  /// Makes the current value of sigma the setpoint (holding still).
  virtual void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept = 0;
  /// Computes J, the error, sigma_dot_ref and the tolerance check.
  virtual void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                        TaskEvaluation& out) const noexcept = 0;

 protected:
  Task(TaskType type, Common common);
  /// The setVector of tasks whose setpoint is a dimension()-vector: checks
  /// size and finiteness, then stores it in setpoint.value.
  [[nodiscard]] CommandResult storeVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                          TaskSetpoint& setpoint) const noexcept;
  /// kOk, or why `value` cannot be a `size`-vector command.
  [[nodiscard]] static CommandResult checkVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                                 int size) noexcept;
  /// Checks the sizes evaluate() relies on (UVMS_ASSERT).
  void checkContext(const TaskContext& context, const TaskEvaluation& out) const noexcept;
  /// K (sigma_d - sigma) + sigma_dot_ff, before saturation.
  void regulate(const TaskSetpoint& setpoint, TaskEvaluation& out) const noexcept;

 private:
  TaskType type_;
  Common common_;
};

/// Scales `v` so that its norm is at most `limit` (direction kept).
void saturateNorm(Eigen::Ref<Eigen::VectorXd> v, double limit) noexcept;

}  // namespace uvms
