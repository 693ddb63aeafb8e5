#pragma once

// Configuration of the navigation filter (navigation_filter.hpp): noise of
// each sensor, its mounting, how long it may stay silent, the outlier gates
// and what makes the estimate valid. Loaded from the `filter:` map of
// apps/config/navigation.yaml, whose comments cite every figure.

#include <array>
#include <string>

#include "libuvms/config/config_node.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace uvms::navigation {

/// The aiding sources the filter fuses, indexing its per-source status.
enum class Aiding : int { kAttitude = 0, kHeading, kDvl, kDepth, kPosition, kCount };
inline constexpr int kAidingCount = static_cast<int>(Aiding::kCount);
/// "attitude", "heading", "dvl", "depth", "position".
const char* aidingName(Aiding aiding) noexcept;

/// Per-sensor settings shared by every aiding source.
struct AidingConfig {
  SensorMount mount;
  /// [s] without an accepted sample before the source counts as missing.
  double timeout = 1.0;
  /// Mahalanobis gate: squared normalized innovation above which a sample
  /// is rejected as an outlier (a chi-square quantile for its dimension).
  double gate = 16.27;
};

/// Everything the filter needs; all noise figures are one-sigma.
struct NavigationFilterConfig {
  /// [m/s^2] gravity in NED (down positive).
  double gravity = 9.81;
  /// [s] of past ticks kept to fuse late measurements at their stamp.
  double history = 0.5;
  /// [s] nominal IMU period; the history holds history / imu_period ticks.
  double imu_period = 0.01;
  /// [s] an IMU step longer than this is not integrated (counted as a gap).
  double max_imu_gap = 0.1;

  SensorMount imu_mount;
  double gyro_noise = 1.745e-5;   ///< [rad/s] per sample
  double accel_noise = 5e-4;      ///< [m/s^2] per sample
  double gyro_bias_walk = 1e-5;   ///< [rad/s/sqrt(s)]
  double accel_bias_walk = 1e-4;  ///< [m/s^2/sqrt(s)]
  double velocity_walk = 0.0;     ///< [m/s/sqrt(s)] accelerations the IMU does not see

  double initial_position_stddev = 1.0;  ///< [m] north and east
  /// [m] down: the vehicle may start at any depth, which the first pressure
  /// sample must be able to tell the filter (a tight figure here gates it).
  double initial_depth_stddev = 100.0;
  double initial_velocity_stddev = 0.5;     ///< [m/s]
  double initial_attitude_stddev = 0.05;    ///< [rad]
  double initial_gyro_bias_stddev = 1e-3;   ///< [rad/s]
  double initial_accel_bias_stddev = 0.01;  ///< [m/s^2]

  AidingConfig attitude;
  double roll_pitch_stddev = 0.0035;        ///< [rad]
  double attitude_heading_stddev = 0.0175;  ///< [rad] heading part of an attitude sample
  AidingConfig heading;
  double heading_stddev = 0.0175;  ///< [rad]
  AidingConfig dvl;
  double dvl_velocity_stddev = 0.01;  ///< [m/s] per axis
  AidingConfig depth;
  double depth_stddev = 0.02;  ///< [m]
  AidingConfig position;       ///< noise comes with each fix

  /// [m] the estimate is invalid once the horizontal position's one-sigma
  /// (sqrt of the north and east variances summed) exceeds this.
  double max_position_stddev = 2.0;

  /// Reads the `filter:` map; unknown, missing or out-of-range keys are
  /// ConfigErrors naming file, line and key.
  static NavigationFilterConfig fromConfig(const ConfigNode& node);
  static NavigationFilterConfig loadFile(const std::string& path);
};

}  // namespace uvms::navigation
