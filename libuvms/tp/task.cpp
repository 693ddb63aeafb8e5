#include "libuvms/tp/task.hpp"

#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

const char* toString(CommandResult result) noexcept {
  switch (result) {
    case CommandResult::kOk:
      return "ok";
    case CommandResult::kUnknownTask:
      return "unknown task";
    case CommandResult::kWrongSetpointKind:
      return "the task does not take this kind of setpoint";
    case CommandResult::kWrongSize:
      return "wrong number of values for the task";
    case CommandResult::kNotFinite:
      return "value is not finite";
    case CommandResult::kNotRotation:
      return "pose rotation is not orthonormal with determinant +1";
  }
  return "unknown result";
}

Task::Task(TaskType type, Common common) : type_(type), common_(std::move(common)) {}

CommandResult Task::setPose(const Eigen::Isometry3d&, TaskSetpoint&) const noexcept {
  return CommandResult::kWrongSetpointKind;
}

CommandResult Task::setVector(const Eigen::Ref<const Eigen::VectorXd>&,
                              TaskSetpoint&) const noexcept {
  return CommandResult::kWrongSetpointKind;
}

CommandResult Task::setFeedForward(const Eigen::Ref<const Eigen::VectorXd>& value,
                                   TaskSetpoint& setpoint) const noexcept {
  const CommandResult result = checkVector(value, dimension());
  if (result == CommandResult::kOk) {
    setpoint.feedforward = value;
  }
  return result;
}

CommandResult Task::storeVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                TaskSetpoint& setpoint) const noexcept {
  const CommandResult result = checkVector(value, dimension());
  if (result == CommandResult::kOk) {
    setpoint.value = value;
    setpoint.set = true;
  }
  return result;
}

CommandResult Task::checkVector(const Eigen::Ref<const Eigen::VectorXd>& value, int size) noexcept {
  if (value.size() != size) {
    return CommandResult::kWrongSize;
  }
  if (!value.allFinite()) {
    return CommandResult::kNotFinite;
  }
  return CommandResult::kOk;
}

void Task::checkContext(const TaskContext& context, const TaskEvaluation& out) const noexcept {
  UVMS_ASSERT(context.kinematics.q.size() == context.model.nq);
  UVMS_ASSERT(context.kinematics.oMf.size() == context.model.frames.size());
  UVMS_ASSERT(out.frame_jacobian.cols() == context.model.nv);
}

void Task::regulate(const TaskSetpoint& setpoint, TaskEvaluation& out) const noexcept {
  UVMS_ASSERT(setpoint.feedforward.size() == dimension());
  out.sigma_dot_ref = common_.gain.cwiseProduct(out.error) + setpoint.feedforward;
}

void saturateNorm(Eigen::Ref<Eigen::VectorXd> v, double limit) noexcept {
  const double norm = v.norm();
  if (norm > limit) {
    v *= limit / norm;
  }
}

}  // namespace uvms
