#include "apps/uvms_mission/navigation_error_monitor.hpp"

#include <algorithm>
#include <cmath>

#include "libuvms/tp/heading_task.hpp"

namespace uvms::apps {

void NavigationErrorMonitor::afterControlTick(double) {
  const mission::TickState& tick = runtime_.state();
  if (tick.status != mission::TickStatus::kOk) {
    return;
  }
  const drivers::sim::PlantState& truth = plant_.state();
  const Eigen::Isometry3d& estimate = tick.sensed.vehicle_pose;
  const Eigen::Vector3d error = estimate.translation() - truth.position;
  const double heading_error = std::abs(
      wrapAngle(heading(estimate.linear()) - heading(truth.orientation.toRotationMatrix())));
  const Eigen::Vector3d velocity_error =
      tick.sensed.vehicle_velocity.head<3>() - truth.twist.head<3>();
  if (samples_ == 0) {
    first_error_ = error;
  }
  last_error_ = error;
  ++samples_;
  const Eigen::Vector3d drift = error - first_error_;
  position_squares_ += drift.squaredNorm();
  position_max_ = std::max(position_max_, drift.norm());
  heading_squares_ += heading_error * heading_error;
  heading_max_ = std::max(heading_max_, heading_error);
  velocity_squares_ += velocity_error.squaredNorm();
  max_position_stddev_ = std::max(max_position_stddev_, tick.sensed.navigation.position_stddev);
}

NavigationErrorRecord NavigationErrorMonitor::record() const {
  NavigationErrorRecord r;
  r.samples = samples_;
  if (samples_ == 0) {
    return r;
  }
  const auto n = static_cast<double>(samples_);
  r.initial_position = first_error_.norm();
  r.position_rms = std::sqrt(position_squares_ / n);
  r.position_max = position_max_;
  r.final_drift = (last_error_ - first_error_).norm();
  r.heading_rms = std::sqrt(heading_squares_ / n);
  r.heading_max = heading_max_;
  r.velocity_rms = std::sqrt(velocity_squares_ / n);
  r.max_position_stddev = max_position_stddev_;
  return r;
}

}  // namespace uvms::apps
