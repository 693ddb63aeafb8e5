#pragma once

// Where a navigation sensor sits on the vehicle: its frame relative to the
// body frame (base_link), read as `{xyz: [x, y, z], rpy: [r, p, y]}` like
// the Stonefish scenario's `<origin>` (girona1000_vectorial.scn), so the
// figures can be copied from there and cited.

#include <Eigen/Geometry>

#include "libuvms/config/config_node.hpp"

namespace uvms::navigation {

/// The sensor frame in the body frame: p_body = rotation * p_sensor + lever_arm.
struct SensorMount {
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();     ///< [m] body frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< sensor to body
};

/// Rotation from roll, pitch, yaw [rad] about fixed x, y, z (URDF and
/// Stonefish convention): Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) noexcept;

/// Roll, pitch, yaw [rad] of a rotation (inverse of rotationFromRpy; yaw in
/// (-pi, pi]).
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation) noexcept;

/// Reads `{xyz: [3 numbers], rpy: [3 numbers]}`; anything else is a
/// ConfigError naming file, line and key. |xyz| <= 10 m, |rpy| <= 2 pi.
SensorMount parseSensorMount(const ConfigNode& node);

}  // namespace uvms::navigation
