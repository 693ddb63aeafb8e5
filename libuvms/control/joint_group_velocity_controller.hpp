#pragma once

// Forwards velocity setpoints to a group of joints: how the task-priority
// solver's joint velocities reach an arm. Setpoints are clamped to each
// joint's velocity limit; a bad setpoint (wrong size, non-finite) is
// rejected and the joints are commanded to stop, never to a garbage speed.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "libuvms/control/controlled_joint.hpp"
#include "libuvms/control/controller.hpp"

namespace uvms {

class ConfigNode;

/// Velocity pass-through for a group of joints (ros_control's
/// velocity_controllers/JointGroupVelocityController).
class JointGroupVelocityController final : public Controller {
 public:
  static constexpr const char* kType = "JointGroupVelocityController";

  /// Throws std::invalid_argument when a joint is unknown to the model or the
  /// hardware, listed twice, or has no velocity interface.
  JointGroupVelocityController(std::string name, const std::vector<std::string>& joints,
                               const Model& model, HardwareInterface& hardware);
  /// `{type, joints: [...]}`; errors are ConfigErrors with file:line.
  static std::unique_ptr<JointGroupVelocityController> fromConfig(const std::string& name,
                                                                  const ConfigNode& node,
                                                                  const Model& model,
                                                                  HardwareInterface& hardware);

  const char* type() const noexcept override { return kType; }
  const std::vector<ControlledJoint>& joints() const noexcept { return joints_; }

  /// New setpoints [rad/s or m/s], in joints() order. On a wrong size or a
  /// non-finite entry the command becomes zero and false is returned.
  [[nodiscard]] bool setCommand(const Eigen::Ref<const Eigen::VectorXd>& velocities) noexcept;
  /// Same, picking this group's joints from a system velocity zeta (the TP
  /// output, Model zeta order). False (and zero) if zeta has the wrong size,
  /// non-finite entries or a joint of the group has no zeta column.
  [[nodiscard]] bool setCommandFromZeta(const Eigen::Ref<const Eigen::VectorXd>& zeta) noexcept;
  /// The setpoints being sent (after clamping).
  const Eigen::VectorXd& command() const noexcept { return command_; }

  void starting(double now) noexcept override;
  void update(double now, double dt) noexcept override;
  void stopping(double now) noexcept override;

 private:
  JointGroupVelocityController(std::string name, std::vector<ControlledJoint> joints,
                               HardwareInterface& hardware);

  std::vector<ControlledJoint> joints_;
  std::vector<JointCommandHandle> commands_;
  Eigen::VectorXd command_;
};

}  // namespace uvms
