#include "libuvms/tp/vehicle_velocity_task.hpp"

#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

VehicleVelocityTask::VehicleVelocityTask(Common common, Params params)
    : Task(TaskType::kVehicleVelocity, std::move(common)), params_(std::move(params)) {}

TaskVector VehicleVelocityTask::rowsOf(
    const Eigen::Matrix<double, 6, 1>& body_twist) const noexcept {
  TaskVector rows(dimension());
  for (int i = 0; i < dimension(); ++i) {
    rows[i] = body_twist[params_.dofs[static_cast<std::size_t>(i)]];
  }
  return rows;
}

CommandResult VehicleVelocityTask::setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                             TaskSetpoint& setpoint) const noexcept {
  return storeVector(value, setpoint);
}

void VehicleVelocityTask::latch(const TaskContext&, TaskSetpoint& setpoint) const noexcept {
  setpoint.value.setZero(dimension());
}

void VehicleVelocityTask::evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                                   TaskEvaluation& out) const noexcept {
  checkContext(context, out);
  UVMS_ASSERT(setpoint.value.size() == dimension());
  UVMS_ASSERT(setpoint.feedforward.size() == dimension());
  const int m = dimension();
  out.jacobian.setZero(m, context.model.nv);
  out.error.resize(m);
  // sigma_dot_ref holds the commanded velocity until the correction is added.
  out.sigma_dot_ref = setpoint.value + setpoint.feedforward;
  for (int i = 0; i < m; ++i) {
    const int dof = params_.dofs[static_cast<std::size_t>(i)];
    out.jacobian(i, dof) = 1.0;
    out.error[i] = out.sigma_dot_ref[i] - context.vehicle_velocity[dof];
  }
  out.sigma_dot_ref += gain().cwiseProduct(out.error);
  out.within_tolerance = out.error.norm() <= params_.tolerance;
}

}  // namespace uvms
