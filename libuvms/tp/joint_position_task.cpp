#include "libuvms/tp/joint_position_task.hpp"

#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

JointPositionTask::JointPositionTask(Common common, Params params)
    : Task(TaskType::kJointPosition, std::move(common)), params_(std::move(params)) {}

CommandResult JointPositionTask::setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                           TaskSetpoint& setpoint) const noexcept {
  return storeVector(value, setpoint);
}

void JointPositionTask::latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept {
  setpoint.value.resize(dimension());
  for (int i = 0; i < dimension(); ++i) {
    const Joint& joint = context.model.joints[params_.joints[static_cast<std::size_t>(i)]];
    setpoint.value[i] = context.kinematics.q[joint.q_index];
  }
}

void JointPositionTask::evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                                 TaskEvaluation& out) const noexcept {
  checkContext(context, out);
  UVMS_ASSERT(setpoint.value.size() == dimension());
  const int m = dimension();
  out.jacobian.setZero(m, context.model.nv);
  out.error.resize(m);
  for (int i = 0; i < m; ++i) {
    const Joint& joint = context.model.joints[params_.joints[static_cast<std::size_t>(i)]];
    out.jacobian(i, joint.zeta_index) = 1.0;
    out.error[i] = setpoint.value[i] - context.kinematics.q[joint.q_index];
  }
  regulate(setpoint, out);
  const double largest = out.sigma_dot_ref.cwiseAbs().maxCoeff();
  if (largest > params_.max_velocity) {
    out.sigma_dot_ref *= params_.max_velocity / largest;
  }
  out.within_tolerance = out.error.cwiseAbs().maxCoeff() <= params_.tolerance;
}

}  // namespace uvms
