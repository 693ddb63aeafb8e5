#include "libuvms/tp/heading_task.hpp"

#include <cmath>
#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

double heading(const Eigen::Matrix3d& R) noexcept {
  return std::atan2(R(1, 0), R(0, 0));
}

double wrapAngle(double angle) noexcept {
  const double wrapped = std::remainder(angle, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

HeadingTask::HeadingTask(Common common, const Params& params)
    : Task(TaskType::kHeading, std::move(common)), params_(params) {}

CommandResult HeadingTask::setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                     TaskSetpoint& setpoint) const noexcept {
  return storeVector(value, setpoint);
}

void HeadingTask::latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept {
  setpoint.value.setConstant(1, heading(context.kinematics.oMf[params_.frame].linear()));
}

void HeadingTask::evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                           TaskEvaluation& out) const noexcept {
  checkContext(context, out);
  UVMS_ASSERT(setpoint.value.size() == 1);
  frameJacobian(context.model, context.kinematics, params_.frame, out.frame_jacobian);
  const Eigen::Matrix3d& R = context.kinematics.oMf[params_.frame].linear();
  const double d = R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0);
  out.jacobian.setZero(1, context.model.nv);
  // Below this the frame's x axis is within ~1e-6 rad of vertical: no heading.
  if (d > 1e-12) {
    const Eigen::Vector3d a(-R(2, 0) * R(0, 0) / d, -R(2, 0) * R(1, 0) / d, 1.0);
    out.jacobian.row(0).noalias() = a.transpose() * out.frame_jacobian.bottomRows<3>();
  }
  out.error.setConstant(1, wrapAngle(setpoint.value[0] - heading(R)));
  regulate(setpoint, out);
  saturateNorm(out.sigma_dot_ref, params_.max_angular_velocity);
  out.within_tolerance = std::abs(out.error[0]) <= params_.tolerance;
}

}  // namespace uvms
