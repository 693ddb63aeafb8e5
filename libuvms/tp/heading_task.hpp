#pragma once

// Heading (yaw about NED down) of a frame: Table 1 task 3 on the vehicle.
//
// sigma = psi = atan2(R_10, R_00) of the frame's rotation R. Differentiating
// with R_dot = [omega]x R (omega in NED) gives
//
//   psi_dot = omega_z - R_20 (R_00 omega_x + R_10 omega_y) / (R_00^2 + R_10^2),
//
// so J = a^T J_angular with a = (-R_20 R_00 / d, -R_20 R_10 / d, 1),
// d = R_00^2 + R_10^2. At d = 0 (the frame's x axis vertical) the heading is
// undefined and the row is zero. The error is wrapped to (-pi, pi] so the
// frame turns the short way.

#include "libuvms/tp/task.hpp"

namespace uvms {

/// Regulates the heading of one frame [rad].
class HeadingTask final : public Task {
 public:
  /// Heading-specific configuration.
  struct Params {
    int frame = -1;
    double tolerance = 0.0;             ///< [rad] on |psi_d - psi|
    double max_angular_velocity = 0.0;  ///< [rad/s] on |sigma_dot_ref|
  };

  HeadingTask(Common common, const Params& params);

  /// Takes a 1-vector: the desired heading [rad].
  [[nodiscard]] CommandResult setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                        TaskSetpoint& setpoint) const noexcept override;
  void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept override;
  void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                TaskEvaluation& out) const noexcept override;

 private:
  Params params_;
};

/// Heading of a rotation (body to NED): atan2(R_10, R_00) [rad].
double heading(const Eigen::Matrix3d& R) noexcept;
/// Angle wrapped to (-pi, pi].
double wrapAngle(double angle) noexcept;

}  // namespace uvms
