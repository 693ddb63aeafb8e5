#pragma once

// The vehicle's navigation output: on uvms, FilteredNavigation
// (drivers/nav/filtered_navigation.hpp) fusing INS, DVL, pressure and GPS as
// the Girona1000's cola2 navigator does.

#include <vector>

#include <Eigen/Geometry>

#include "drivers/interfaces/device.hpp"

namespace uvms::drivers {

/// Vehicle body frame (base_link) state in NED.
struct NavigationSample {
  double stamp = -1.0;                                              ///< [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m] NED
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to NED
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        ///< [m/s] body frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< [rad/s] body frame
  /// How far the pose may be trusted, from the filter's covariance: one-sigma
  /// of the horizontal position [m] and of the heading [rad] (0: unknown).
  double position_stddev = 0.0;
  double heading_stddev = 0.0;
  /// Bit i set: aiding source navigation::Aiding(i) (attitude, heading, dvl,
  /// depth, position) has delivered no accepted sample within its timeout.
  unsigned missing_aiding = 0;
};

/// A source of vehicle pose and velocity.
class NavigationDevice : public Device {
 public:
  virtual const NavigationSample& sample() const noexcept = 0;
  /// The sensors behind the navigation, each a Device whose health is its
  /// link's (heard within its timeout or not), so that a lost sensor is
  /// named; the navigation drives them, their own start, update and stop do
  /// nothing. They live as long as the navigation. Called at construction
  /// time (it allocates), never in the tick. Default: none.
  [[nodiscard]] virtual std::vector<const Device*> sensors() const { return {}; }
};

}  // namespace uvms::drivers
