#pragma once

// The contact-force tick of the Bravo probe, wired to the model's frames:
// FT processing -> adaptive admittance -> reaction feed-forward.

#include <Eigen/Geometry>

#include "libuvms/force/adaptive_admittance.hpp"
#include "libuvms/force/force_config.hpp"
#include "libuvms/force/ft_processing.hpp"
#include "libuvms/force/reaction_feedforward.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"

namespace uvms {

/// Everything the contact-force tick produces.
struct ContactForceOutput {
  ContactWrench contact;        ///< processed FT sample (ft_processing.hpp)
  AdmittanceOutput admittance;  ///< compliant setpoint of task 7
  /// Body wrench for libuvms/vehicle (reaction_feedforward.hpp convention);
  /// zero while the admittance sees no contact.
  Wrench feedforward = Wrench::Zero();
  /// Load the reaction and the feed-forward leave on the magnet (NED, about
  /// the magnet frame's origin), for monitoring against its holding limits.
  Wrench attachment_load = Wrench::Zero();
};

/// FtProcessor + AdaptiveAdmittance + reaction feed-forward on the frames
/// with roles "ft_sensor", "probe_tip", "magnet" and the vehicle body frame.
class ContactForceController {
 public:
  /// Resolves the frame roles (std::out_of_range naming a missing role).
  ContactForceController(const Model& model, const ForceConfig& config);

  void requestTare() noexcept { ft_.requestTare(); }
  /// Starts a new touch goal: admittance at rest with desired wrench `desired`.
  void startTouch(const Wrench& desired) noexcept;

  /// One control tick. `data` must hold forward kinematics at the measured
  /// configuration; `raw` is the FT reading (ft_processing.hpp convention),
  /// `desired_pose` the probe-tip setpoint behind the surface (NED).
  [[nodiscard]] const ContactForceOutput& update(const Data& data, const Wrench& raw,
                                                 const Eigen::Isometry3d& desired_pose,
                                                 double dt) noexcept;
  const ContactForceOutput& output() const noexcept { return out_; }

  /// Share c of the probe reaction the feed-forward cancels, in [0, 1]
  /// (starts at the configuration's compensation_factor; the mission sets
  /// it per phase). Throws std::invalid_argument outside [0, 1].
  void setCompensationFactor(double factor);
  double compensationFactor() const noexcept { return compensation_factor_; }

  const FtProcessor& ftProcessor() const noexcept { return ft_; }
  const AdaptiveAdmittance& admittance() const noexcept { return admittance_; }

 private:
  int sensor_frame_;
  int tip_frame_;
  int magnet_frame_;
  double compensation_factor_;
  FtProcessor ft_;
  AdaptiveAdmittance admittance_;
  ContactForceOutput out_;
};

}  // namespace uvms
