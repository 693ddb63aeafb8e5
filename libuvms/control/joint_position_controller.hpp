#pragma once

// Drives one joint to a position setpoint: the ECA magnet piston. Either the
// device servos position itself (interface: position, the setpoint is
// forwarded) or it takes velocities (interface: velocity, a PID on the
// position error, clamped to the joint's velocity limit).

#include <memory>
#include <string>

#include "libuvms/control/controlled_joint.hpp"
#include "libuvms/control/controller.hpp"
#include "libuvms/control/joint_pid.hpp"

namespace uvms {

class ConfigNode;

/// Single-joint position controller (ros_control's JointPositionController,
/// position_ or velocity_controllers flavour chosen by `interface`).
class JointPositionController final : public Controller {
 public:
  static constexpr const char* kType = "JointPositionController";

  /// Throws std::invalid_argument when the joint is unknown, lacks the
  /// interface, or the tolerance is not positive.
  JointPositionController(std::string name, const std::string& joint, CommandInterface interface,
                          const PidGains& gains, double tolerance, const Model& model,
                          HardwareInterface& hardware);
  /// `{type, joint, interface: position|velocity, tolerance, gains: {p, i, d,
  /// i_clamp}}` (gains only, and then required, for the velocity interface).
  static std::unique_ptr<JointPositionController> fromConfig(const std::string& name,
                                                             const ConfigNode& node,
                                                             const Model& model,
                                                             HardwareInterface& hardware);

  const char* type() const noexcept override { return kType; }
  const ControlledJoint& joint() const noexcept { return joint_; }
  CommandInterface interface() const noexcept { return command_.interface(); }

  /// New setpoint [rad or m]; rejected (false, setpoint unchanged) when not
  /// finite or outside the joint's limits.
  [[nodiscard]] bool setSetpoint(double position) noexcept;
  double setpoint() const noexcept { return setpoint_; }
  /// Whether the measured position is within the tolerance of the setpoint.
  bool atSetpoint() const noexcept;
  double tolerance() const noexcept { return tolerance_; }

  /// Holds the current position.
  void starting(double now) noexcept override;
  void update(double now, double dt) noexcept override;
  /// Stops where the joint is (zero velocity / current position).
  void stopping(double now) noexcept override;

 private:
  ControlledJoint joint_;
  JointCommandHandle command_;
  JointPid pid_;
  double tolerance_;
  double setpoint_ = 0.0;
};

}  // namespace uvms
