#include "libuvms/tp/joint_limit_task.hpp"

#include <utility>

#include "libuvms/common/assert.hpp"

namespace uvms {

JointLimitTask::JointLimitTask(Common common, Params params)
    : Task(TaskType::kJointLimits, std::move(common)), params_(std::move(params)) {}

void JointLimitTask::updateBoundary(const TaskContext& context,
                                    JointLimitState& state) const noexcept {
  UVMS_ASSERT(context.kinematics.q.size() == context.model.nq);
  const double margin = params_.activation_margin;
  const double leave = margin + params_.hysteresis;
  for (int i = 0; i < dimension(); ++i) {
    const Joint& joint = context.model.joints[params_.joints[static_cast<std::size_t>(i)]];
    const double q = context.kinematics.q[joint.q_index];
    LimitSide& side = state.side[static_cast<std::size_t>(i)];
    switch (side) {
      case LimitSide::kNone:
        if (q < joint.lower + margin) {
          side = LimitSide::kLower;
        } else if (q > joint.upper - margin) {
          side = LimitSide::kUpper;
        }
        break;
      case LimitSide::kLower:
        if (q > joint.lower + leave) {
          side = LimitSide::kNone;
        }
        break;
      case LimitSide::kUpper:
        if (q < joint.upper - leave) {
          side = LimitSide::kNone;
        }
        break;
    }
  }
}

bool JointLimitTask::releases(int row, const Model& model, const JointLimitState& state,
                              const VelocityVector& zeta) const noexcept {
  UVMS_ASSERT(row >= 0 && row < dimension());
  UVMS_ASSERT(zeta.size() == model.nv);
  const auto r = static_cast<std::size_t>(row);
  const Joint& joint = model.joints[params_.joints[r]];
  const double needed = state.applied[r] ? params_.release_velocity : 0.0;
  switch (state.side[r]) {
    case LimitSide::kLower:
      return zeta[joint.zeta_index] >= needed;
    case LimitSide::kUpper:
      return zeta[joint.zeta_index] <= -needed;
    case LimitSide::kNone:
      break;
  }
  return true;
}

void JointLimitTask::latch(const TaskContext&, TaskSetpoint&) const noexcept {}

void JointLimitTask::evaluate(const TaskContext& context, const TaskSetpoint&,
                              TaskEvaluation& out) const noexcept {
  checkContext(context, out);
  const int m = dimension();
  out.jacobian.setZero(m, context.model.nv);
  out.error.resize(m);
  for (int i = 0; i < m; ++i) {
    const Joint& joint = context.model.joints[params_.joints[static_cast<std::size_t>(i)]];
    const double q = context.kinematics.q[joint.q_index];
    out.jacobian(i, joint.zeta_index) = 1.0;
    const double lower_edge = joint.lower + params_.activation_margin;
    const double upper_edge = joint.upper - params_.activation_margin;
    out.error[i] = q < lower_edge ? lower_edge - q : (q > upper_edge ? upper_edge - q : 0.0);
  }
  out.sigma_dot_ref = gain().cwiseProduct(out.error);
  out.within_tolerance = out.error.isZero(0.0);
}

}  // namespace uvms
