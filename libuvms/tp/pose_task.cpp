#include "libuvms/tp/pose_task.hpp"

#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

Eigen::Vector3d orientationError(const Eigen::Matrix3d& desired,
                                 const Eigen::Matrix3d& current) noexcept {
  const Eigen::Quaterniond error(Eigen::Quaterniond(desired) *
                                 Eigen::Quaterniond(current).conjugate());
  // Eigen's AngleAxis picks the shortest path (angle in [0, pi]) from the sign of w.
  const Eigen::AngleAxisd rotation(error.normalized());
  return rotation.angle() * rotation.axis();
}

int poseTaskDimension(PoseComponents components) noexcept {
  return components == PoseComponents::kFull ? 6 : 3;
}

bool isRotation(const Eigen::Matrix3d& R) noexcept {
  return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         R.determinant() > 0.0;
}

PoseTask::PoseTask(Common common, const Params& params)
    : Task(TaskType::kPose, std::move(common)), params_(params) {}

CommandResult PoseTask::setPose(const Eigen::Isometry3d& pose,
                                TaskSetpoint& setpoint) const noexcept {
  if (!pose.translation().allFinite() || !pose.linear().allFinite()) {
    return CommandResult::kNotFinite;
  }
  if (params_.components != PoseComponents::kPosition && !isRotation(pose.linear())) {
    return CommandResult::kNotRotation;
  }
  setpoint.pose = pose;
  setpoint.set = true;
  return CommandResult::kOk;
}

CommandResult PoseTask::setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                  TaskSetpoint& setpoint) const noexcept {
  if (params_.components != PoseComponents::kPosition) {
    return CommandResult::kWrongSetpointKind;
  }
  const CommandResult result = checkVector(value, 3);
  if (result == CommandResult::kOk) {
    setpoint.pose.translation() = value;
    setpoint.set = true;
  }
  return result;
}

void PoseTask::latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept {
  setpoint.pose = context.kinematics.oMf[params_.frame];
}

void PoseTask::evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                        TaskEvaluation& out) const noexcept {
  checkContext(context, out);
  frameJacobian(context.model, context.kinematics, params_.frame, out.frame_jacobian);
  const Eigen::Isometry3d& placement = context.kinematics.oMf[params_.frame];
  const Eigen::Vector3d position_error = setpoint.pose.translation() - placement.translation();
  bool position_ok = true;
  bool orientation_ok = true;
  switch (params_.components) {
    case PoseComponents::kFull: {
      out.jacobian = out.frame_jacobian;
      out.error.resize(6);
      out.error.head<3>() = position_error;
      out.error.tail<3>() = orientationError(setpoint.pose.linear(), placement.linear());
      regulate(setpoint, out);
      saturateNorm(out.sigma_dot_ref.head<3>(), params_.max_linear_velocity);
      saturateNorm(out.sigma_dot_ref.tail<3>(), params_.max_angular_velocity);
      position_ok = out.error.head<3>().norm() <= params_.position_tolerance;
      orientation_ok = out.error.tail<3>().norm() <= params_.orientation_tolerance;
      break;
    }
    case PoseComponents::kPosition:
      out.jacobian = out.frame_jacobian.topRows<3>();
      out.error = position_error;
      regulate(setpoint, out);
      saturateNorm(out.sigma_dot_ref, params_.max_linear_velocity);
      position_ok = out.error.norm() <= params_.position_tolerance;
      break;
    case PoseComponents::kOrientation:
      out.jacobian = out.frame_jacobian.bottomRows<3>();
      out.error = orientationError(setpoint.pose.linear(), placement.linear());
      regulate(setpoint, out);
      saturateNorm(out.sigma_dot_ref, params_.max_angular_velocity);
      orientation_ok = out.error.norm() <= params_.orientation_tolerance;
      break;
  }
  out.within_tolerance = position_ok && orientation_ok;
}

}  // namespace uvms
