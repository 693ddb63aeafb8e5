#pragma once

// Vehicle body-velocity tracking: Table 1 task 4.
//
// The rows select components of the vehicle body twist (the first six zeta
// columns), so J zeta is the commanded body velocity. The commanded velocity
// is the setpoint v_d plus the feed-forward v_ff (both in the task's rows,
// i.e. its configured DOFs in order); with the measured body velocity v,
//
//   error = (v_d + v_ff) - v,   sigma_dot_ref = (v_d + v_ff) + K error,
//
// i.e. the commanded velocity is feed-forward and K a correction on the
// measured velocity. With K = 0 (the default hierarchy) only the commanded
// velocity remains: the task asks for it whatever the vehicle does, which is
// what pushing against the structure to test the magnet needs. A task
// without setpoint or feed-forward asks for zero.

#include <vector>

#include "libuvms/tp/task.hpp"

namespace uvms {

/// Tracks a body-velocity setpoint on some vehicle DOFs.
class VehicleVelocityTask final : public Task {
 public:
  /// Velocity-specific configuration.
  struct Params {
    std::vector<int> dofs;   ///< VehicleDof of each row
    double tolerance = 0.0;  ///< [m/s, rad/s] on |v_d + v_ff - v|
  };

  VehicleVelocityTask(Common common, Params params);

  const std::vector<int>& dofs() const noexcept { return params_.dofs; }
  /// The components of a body twist [v; w] this task's rows stand for, in
  /// row order: what setVector and setFeedForward take.
  TaskVector rowsOf(const Eigen::Matrix<double, 6, 1>& body_twist) const noexcept;

  /// Takes the desired body velocity of each configured DOF, in order.
  [[nodiscard]] CommandResult setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                        TaskSetpoint& setpoint) const noexcept override;
  void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept override;
  void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                TaskEvaluation& out) const noexcept override;

 private:
  Params params_;
};

}  // namespace uvms
