#pragma once

// Pose regulation of a frame in NED: position, orientation or both (Table 1
// tasks 2, 5, 6 and 7; task 2 is the vehicle frame limited to position).
//
// sigma is the frame's placement; rows are the linear velocity of its origin
// and its angular velocity, both in NED (the rows of frameJacobian). The
// error is [p_d - p; e_o] with the orientation error
//
//   e_o = theta * u,   where (u, theta) is the rotation R_d R^T, theta in [0, pi],
//
// taken from the quaternion q_d q^* on its shortest path (w >= 0): it has no
// singularity and its norm is the angle left to turn. Near e_o = 0,
// d(e_o)/dt = -omega, so sigma_dot_ref = K e converges exponentially.
// Saturation limits the linear and angular parts of sigma_dot_ref to their
// own maximum norms, keeping each direction.

#include "libuvms/tp/task.hpp"

namespace uvms {

/// Which parts of the pose a PoseTask regulates.
enum class PoseComponents { kFull, kPosition, kOrientation };

/// Orientation error e_o = theta u of R_desired R_current^T (NED), theta <= pi.
Eigen::Vector3d orientationError(const Eigen::Matrix3d& desired,
                                 const Eigen::Matrix3d& current) noexcept;

/// Regulates the pose (or its position or orientation part) of one frame.
class PoseTask final : public Task {
 public:
  /// Pose-specific configuration; tolerances and limits in SI units.
  struct Params {
    int frame = -1;
    PoseComponents components = PoseComponents::kFull;
    double position_tolerance = 0.0;     ///< [m] on |p_d - p|
    double orientation_tolerance = 0.0;  ///< [rad] on theta
    double max_linear_velocity = 0.0;    ///< [m/s] on |sigma_dot_ref linear|
    double max_angular_velocity = 0.0;   ///< [rad/s] on |sigma_dot_ref angular|
  };

  PoseTask(Common common, const Params& params);

  int frame() const noexcept { return params_.frame; }
  PoseComponents components() const noexcept { return params_.components; }

  /// Any kind takes a pose; position-only tasks ignore its rotation.
  [[nodiscard]] CommandResult setPose(const Eigen::Isometry3d& pose,
                                      TaskSetpoint& setpoint) const noexcept override;
  /// Position-only tasks also take a 3-vector (NED position) [m].
  [[nodiscard]] CommandResult setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                        TaskSetpoint& setpoint) const noexcept override;
  void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept override;
  void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                TaskEvaluation& out) const noexcept override;

 private:
  Params params_;
};

/// Dimension of a pose task regulating `components` (6 or 3).
int poseTaskDimension(PoseComponents components) noexcept;

/// True when R is orthonormal with determinant +1 (to 1e-6).
bool isRotation(const Eigen::Matrix3d& R) noexcept;

}  // namespace uvms
