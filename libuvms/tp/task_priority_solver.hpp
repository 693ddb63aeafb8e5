#pragma once

// The task-priority solver: the preallocated workspace and runtime state of
// one TaskHierarchy, and the control tick that turns the tasks into zeta.
//
// Each tick (solve):
//  1. advances the enable/disable transitions by the time elapsed on the
//     injected clock since the previous tick (task_transition.hpp; a command
//     given between two ticks counts from the earlier one);
//  2. evaluates every task at the current kinematics (J, error,
//     sigma_dot_ref; disabled tasks too, so their errors are reported);
//  3. finds the joints at a boundary of a set task (joint_limit_task.hpp) and
//     activates them as an active set: the hierarchy is solved with no
//     boundary row applied, every boundary joint the solution does not move
//     back inside enters, and the hierarchy is solved again, until the
//     solution moves every joint left out back inside (the set-based tasks
//     of Moe et al. 2016, activated greedily instead of by searching the 2^n
//     combinations). Rows only enter within a tick, so it costs at most one
//     recursion pass per boundary joint, plus one;
//  4. for each hierarchy of the transition blend (one when no transition
//     runs), runs the recursion (priority_recursion.hpp) with uncontrolled
//     vehicle DOFs as zero columns and scales its solution into the velocity
//     limits keeping its direction (velocity_scaling.hpp); zeta is the
//     weighted sum of these solutions.
//
// A tick therefore costs one recursion pass normally, and at most
// (boundary joints + 1) x 2^max_running_transitions passes.
//
// Runtime commands (setEnabled, setSetpoint, setFeedForward) address tasks
// by TaskId (resolved from the name once: TaskHierarchy::find/require), are
// meant to be called between ticks (the mission does so at 10 Hz), and
// neither allocate nor throw: they return a CommandResult.
// Setpoints are NED poses/positions, headings [rad], body velocities or joint
// positions, depending on the task. A task enabled without a setpoint holds
// the value it has on the first tick it is enabled; a disabled task forgets
// its setpoint and feed-forward once its transition has ended (unless a new
// setpoint came after the disable command), so enabling it again without a
// setpoint never drives it back to a stale target.
//
// The solver keeps references to the Model and the TaskHierarchy: both must
// outlive it.

#include <vector>

#include <Eigen/Core>

#include "libuvms/common/assert.hpp"
#include "libuvms/common/nodiscard.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/tp/joint_limit_task.hpp"
#include "libuvms/tp/priority_recursion.hpp"
#include "libuvms/tp/task.hpp"
#include "libuvms/tp/task_hierarchy.hpp"
#include "libuvms/tp/task_transition.hpp"

namespace uvms {

/// What one task did on the last tick.
struct TaskReport {
  bool enabled = false;  ///< commanded state (a transition may still run)
  /// Share of the blended solution whose hierarchy includes the task, in
  /// [0, 1]: 1 when enabled and settled, in between during a transition.
  double weight = 0.0;
  /// Took part in the solution: weight > 0 and, for set tasks, at least one
  /// row applied.
  bool active = false;
  TaskVector error;         ///< sigma_d - sigma (set tasks: edge - q inside a band)
  double error_norm = 0.0;  ///< |error|
  bool within_tolerance = false;
  TaskVector sigma_dot_ref;  ///< set tasks: 0 on rows not applied
  TaskVector achieved;       ///< J zeta with the final zeta
  /// Of J N_{k-1} in the blend's dominant hierarchy (rank 0 when not in it).
  Conditioning conditioning;
  /// Set tasks: rows in the hierarchy this tick.
  std::array<bool, kMaxTaskRows> applied{};
  /// Set tasks: rows that entered the hierarchy since start-up.
  int activations = 0;
};

/// Outcome of a tick.
enum class UVMS_NODISCARD SolveStatus {
  kOk,
  kNonFiniteInput,  ///< q, vehicle pose, vehicle velocity or time not finite: zeta = 0
};

/// Workspace, runtime commands and control tick of a task hierarchy.
class TaskPrioritySolver {
 public:
  /// Preallocates everything the tick needs. Tasks start as the hierarchy
  /// says (no transition running). Throws std::invalid_argument when the
  /// hierarchy was built for a model with another number of velocities.
  TaskPrioritySolver(const Model& model, const TaskHierarchy& hierarchy);

  /// Enables or disables a task: a transition over its ramp_time from the
  /// next tick (task_transition.hpp).
  [[nodiscard]] CommandResult setEnabled(TaskId task, bool enabled) noexcept;
  /// Pose setpoint (NED) of a pose task (position-only tasks use its translation).
  [[nodiscard]] CommandResult setSetpoint(TaskId task, const Eigen::Isometry3d& pose) noexcept;
  /// Vector setpoint: position [3] of a position-only pose task, heading [1],
  /// body velocities of a vehicle_velocity task, joint positions.
  [[nodiscard]] CommandResult setSetpoint(TaskId task,
                                          const Eigen::Ref<const Eigen::VectorXd>& value) noexcept;
  /// Heading setpoint [rad] (a 1-vector setpoint).
  [[nodiscard]] CommandResult setSetpoint(TaskId task, double value) noexcept;
  /// Feed-forward sigma_dot_ff of a task (size: its dimension; a
  /// vehicle_velocity task's rows are its DOFs, VehicleVelocityTask::rowsOf).
  [[nodiscard]] CommandResult setFeedForward(
      TaskId task, const Eigen::Ref<const Eigen::VectorXd>& value) noexcept;
  /// Ends every transition, pending commands included, at once (start-up,
  /// offline tools).
  void completeTransitions() noexcept;

  /// One control tick. `kinematics` holds forwardKinematics of the current
  /// vehicle pose and q; `vehicle_velocity` is the measured body twist
  /// [v; w]; `now` [s] comes from the injected clock. Allocation-free.
  [[nodiscard]] SolveStatus solve(const Data& kinematics,
                                  const Eigen::Matrix<double, 6, 1>& vehicle_velocity,
                                  double now) noexcept;

  /// zeta of the last tick (nv): vehicle body twist then arm joint velocities.
  const Eigen::VectorXd& zeta() const noexcept { return zeta_; }
  /// Factor of the final scaling of the blend's dominant hierarchy, in (0, 1].
  double scale() const noexcept { return scale_; }
  /// Recursion passes of the last tick (1 unless boundary joints were
  /// searched or transitions were running).
  int passes() const noexcept { return passes_; }
  SolveStatus status() const noexcept { return status_; }
  /// Report of the task `id` names (a valid id of the hierarchy).
  const TaskReport& report(TaskId id) const noexcept {
    UVMS_ASSERT(id.valid() && id.priority() < hierarchy_.size());
    return tasks_[static_cast<std::size_t>(id.priority())].report;
  }
  const TaskHierarchy& hierarchy() const noexcept { return hierarchy_; }

 private:
  struct Runtime {
    Runtime(const Task& task, int nv);
    TaskSetpoint setpoint;
    TaskEvaluation evaluation;
    TaskReport report;
    JointLimitState limits;
    std::array<bool, kMaxTaskRows> pass_applied{};
    bool forget_when_off = false;
  };
  struct Candidate {
    int task = 0;
    int row = 0;
  };

  /// The runtime of `task`, or nullptr when it names no task.
  Runtime* runtime(TaskId task) noexcept;
  /// Rows `task` adds to the recursion in this pass (set tasks: applied rows).
  int rowsInPass(int task) const noexcept;
  void runPass(std::uint64_t enabled, bool dominant) noexcept;
  void blendPasses() noexcept;
  /// Applies every left-out candidate the last solution does not release;
  /// false when there was none.
  bool activateEscapingRows() noexcept;
  void writeReports() noexcept;

  const Model& model_;
  const TaskHierarchy& hierarchy_;
  std::vector<Runtime> tasks_;
  std::vector<double> ramp_times_;
  TransitionSet transitions_;
  std::vector<Candidate> candidates_;
  std::vector<int> uncontrolled_;
  PriorityRecursion recursion_;
  TaskMatrix set_rows_;
  TaskVector set_reference_;
  VelocityVector pass_zeta_;
  VelocityVector solution_;
  Eigen::VectorXd zeta_;
  double scale_ = 1.0;
  int passes_ = 0;
  SolveStatus status_ = SolveStatus::kOk;
  bool has_time_ = false;
  double last_time_ = 0.0;
};

}  // namespace uvms
