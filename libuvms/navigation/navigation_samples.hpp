#pragma once

// The typed samples the navigation filter consumes. Each is what one sensor
// says, in that sensor's own frame, stamped with the host time at which the
// measurement was valid (receive time minus the sensor's latency). The
// vehicle's drivers (drivers/nav) and the simulator produce exactly these,
// so the filter cannot tell them apart; mounting (lever arm and rotation)
// is applied by the filter from its configuration, never by the producer.

#include <variant>

#include <Eigen/Geometry>

namespace uvms::navigation {

/// Angular rate and specific force from the INS/AHRS inertial unit.
struct ImuSample {
  double stamp = 0.0;                                          ///< [s] host time
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s] sensor frame
  /// Specific force (acceleration minus gravity) [m/s^2], sensor frame: a
  /// unit at rest, z down, reads (0, 0, -9.81).
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();
};

/// Full attitude from an AHRS ($PASHR, an INS's attitude output).
struct AttitudeSample {
  double stamp = 0.0;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< sensor frame to NED
};

/// True heading alone ($--HDT from a gyrocompass or GNSS compass).
struct HeadingSample {
  double stamp = 0.0;
  double heading = 0.0;  ///< [rad] of the sensor's x axis from north, clockwise
};

/// DVL bottom-track velocity of the transducer head over the ground.
struct DvlSample {
  double stamp = 0.0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s] DVL (instrument) frame
  bool bottom_lock = false;  ///< false: no valid bottom track (velocity meaningless)
  double altitude = 0.0;     ///< [m] mean range to the bottom along the vertical, 0 if unknown
};

/// Depth of the pressure sensor below the surface.
struct DepthSample {
  double stamp = 0.0;
  double depth = 0.0;  ///< [m], positive down
};

/// A position fix of the antenna or transponder in the filter's local NED
/// frame (GPS converted through navigation::LocalTangentPlane, or USBL).
struct PositionFixSample {
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] NED
  /// [m] one-sigma error per axis; GPS has no useful down component and
  /// sets has_down = false (only north and east are fused).
  Eigen::Vector3d stddev = Eigen::Vector3d::Constant(1.0);
  bool has_down = false;
  /// false: the receiver reports that it has no fix (NMEA GGA quality 0, a
  /// GPS antenna under water): its link is alive, position and stddev are
  /// meaningless and the filter does not fuse the sample.
  bool fix = true;
};

/// Any aiding measurement, as queued for the filter.
using AidingSample =
    std::variant<AttitudeSample, HeadingSample, DvlSample, DepthSample, PositionFixSample>;

/// The stamp of any aiding sample [s].
inline double stampOf(const AidingSample& sample) noexcept {
  return std::visit([](const auto& s) noexcept { return s.stamp; }, sample);
}

}  // namespace uvms::navigation
