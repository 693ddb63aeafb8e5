#pragma once

// Joints driven by one device: an arm (ECA joints 1-4, Bravo joints 1-6) or
// the ECA magnet piston. The device's columns (feedback and commands) are in
// its own order, the one its configuration lists (the Model's arm for the
// simulator), and jointNames() gives the Model joint of each column: the
// mission maps columns onto the Model by these names, never by position, so
// reordering a device's joints in YAML cannot miswire an arm.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "drivers/interfaces/device.hpp"

namespace uvms::drivers {

/// Latest joint feedback of a device, in SI units in the URDF's joint range.
struct JointFeedback {
  double stamp = -1.0;       ///< [s] time the feedback was received
  Eigen::VectorXd position;  ///< [rad] or [m]
  Eigen::VectorXd velocity;  ///< [rad/s] or [m/s]
  Eigen::VectorXd effort;    ///< [N m] or [N]; zero where the device reports none
};

/// A device with servoed joints accepting velocity or position commands.
class JointDevice : public Device {
 public:
  /// The Model joint name of each column, in command/feedback order.
  virtual const std::vector<std::string>& jointNames() const noexcept = 0;
  virtual const JointFeedback& feedback() const noexcept = 0;
  /// Velocity setpoints [rad/s or m/s], sent at the next update(); the
  /// device clamps them to its limits. Allocation-free.
  virtual void commandVelocity(const Eigen::Ref<const Eigen::VectorXd>& velocity) noexcept = 0;
  /// Position setpoints [rad or m] for devices that servo position (the
  /// piston); devices that cannot return false and keep their last command.
  virtual bool commandPosition(const Eigen::Ref<const Eigen::VectorXd>& position) noexcept = 0;
};

}  // namespace uvms::drivers
