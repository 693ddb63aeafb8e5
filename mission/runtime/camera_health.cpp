#include "mission/runtime/camera_health.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace uvms::mission {

CameraHealth::CameraHealth(double frame_timeout, const Clock& clock, NewestFrame newest_frame)
    : frame_timeout_(frame_timeout), clock_(clock), newest_frame_(std::move(newest_frame)) {
  if (!(frame_timeout > 0.0) || !newest_frame_) {
    throw std::invalid_argument(
        "CameraHealth: the frame timeout must be > 0 and the newest-frame source set");
  }
}

drivers::DeviceHealth CameraHealth::health() const noexcept {
  drivers::DeviceHealth health;
  health.last_feedback = newest_frame_();
  if (health.last_feedback < 0.0) {
    health.state = drivers::DeviceState::kStarting;
    health.reason = "no camera frame yet";
  } else if (clock_.now() - health.last_feedback <= frame_timeout_) {
    health.state = drivers::DeviceState::kOk;
    health.reason = "ok";
  } else {
    health.state = drivers::DeviceState::kFault;
    health.reason = "no camera frame within its timeout";
  }
  return health;
}

bool CameraHealth::silent(double since, double now) const noexcept {
  return now - std::max(newest_frame_(), since) > frame_timeout_;
}

std::string CameraHealth::silenceReason(double since, double now) const {
  const double newest = newest_frame_();
  std::ostringstream reason;
  reason << std::fixed << std::setprecision(2) << "camera: no frame within its timeout ("
         << frame_timeout_ << " s): ";
  if (newest < since) {
    reason << "none for " << now - since << " s since the localization started";
  } else {
    reason << "the newest is " << now - newest << " s old";
  }
  return reason.str();
}

}  // namespace uvms::mission
