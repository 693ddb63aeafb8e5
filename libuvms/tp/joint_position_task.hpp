#pragma once

// Joint configuration regulation: drives some arm joints to given positions
// (e.g. a preferred posture for the lowest priority). J selects the joints'
// zeta columns; the error is q_d - q; sigma_dot_ref is saturated in its
// largest component (uniform scaling, direction kept).

#include <vector>

#include "libuvms/tp/task.hpp"

namespace uvms {

/// Regulates the positions of a list of arm joints [rad or m].
class JointPositionTask final : public Task {
 public:
  /// Joint-specific configuration.
  struct Params {
    std::vector<int> joints;    ///< indices into Model::joints (arm joints)
    double tolerance = 0.0;     ///< on max |q_d - q|
    double max_velocity = 0.0;  ///< on max |sigma_dot_ref|
  };

  JointPositionTask(Common common, Params params);

  /// Takes the desired position of each configured joint, in order.
  [[nodiscard]] CommandResult setVector(const Eigen::Ref<const Eigen::VectorXd>& value,
                                        TaskSetpoint& setpoint) const noexcept override;
  void latch(const TaskContext& context, TaskSetpoint& setpoint) const noexcept override;
  void evaluate(const TaskContext& context, const TaskSetpoint& setpoint,
                TaskEvaluation& out) const noexcept override;

 private:
  Params params_;
};

}  // namespace uvms
