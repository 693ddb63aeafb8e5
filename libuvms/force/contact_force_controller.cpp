#include "libuvms/force/contact_force_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "libuvms/common/assert.hpp"

namespace uvms {

ContactForceController::ContactForceController(const Model& model, const ForceConfig& config)
    : sensor_frame_(model.roleFrame("ft_sensor")),
      tip_frame_(model.roleFrame("probe_tip")),
      magnet_frame_(model.roleFrame("magnet")),
      compensation_factor_(config.feedforward.compensation_factor),
      ft_(config.ft_processing),
      admittance_(config.admittance) {}

void ContactForceController::setCompensationFactor(double factor) {
  if (!(factor >= 0.0 && factor <= 1.0)) {
    throw std::invalid_argument("feed-forward compensation factor " + std::to_string(factor) +
                                " is outside [0, 1]");
  }
  compensation_factor_ = factor;
}

void ContactForceController::startTouch(const Wrench& desired) noexcept {
  admittance_.reset();
  admittance_.setDesiredWrench(desired);
}

const ContactForceOutput& ContactForceController::update(const Data& data, const Wrench& raw,
                                                         const Eigen::Isometry3d& desired_pose,
                                                         double dt) noexcept {
  UVMS_ASSERT(data.oMf.size() >
              static_cast<std::size_t>(std::max({sensor_frame_, tip_frame_, magnet_frame_})));
  const Eigen::Isometry3d& sensor = data.oMf[static_cast<std::size_t>(sensor_frame_)];
  const Eigen::Isometry3d& tip = data.oMf[static_cast<std::size_t>(tip_frame_)];
  const Eigen::Isometry3d& body = data.oMf[0];
  out_.contact = ft_.update(raw, sensor, tip, dt);
  out_.admittance = admittance_.update(desired_pose, tip, out_.contact.world, dt);

  const Eigen::Vector3d force = out_.admittance.in_contact
                                    ? Eigen::Vector3d(out_.contact.world.head<3>())
                                    : Eigen::Vector3d::Zero();
  out_.feedforward = reactionFeedforward(force, tip.translation(), body, compensation_factor_);
  out_.attachment_load = attachmentLoad(
      force, tip.translation(), data.oMf[static_cast<std::size_t>(magnet_frame_)].translation(),
      body, out_.feedforward);
  return out_;
}

}  // namespace uvms
