#include "libuvms/navigation/sensor_mount.hpp"

#include <cmath>

namespace uvms::navigation {

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) noexcept {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& r) noexcept {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

SensorMount parseSensorMount(const ConfigNode& node) {
  node.expectOnly({"xyz", "rpy"});
  constexpr double kMaxLever = 10.0;  // [m] the Girona1000 is 1.9 m long
  constexpr double kMaxAngle = 2.0 * 3.14159265358979323846;
  const std::vector<double> xyz = node.getNumbers("xyz", 3);
  const std::vector<double> rpy = node.getNumbers("rpy", 3);
  for (double v : xyz) {
    if (!std::isfinite(v) || std::abs(v) > kMaxLever)
      node["xyz"].fail("lever arm component beyond 10 m");
  }
  for (double v : rpy) {
    if (!std::isfinite(v) || std::abs(v) > kMaxAngle)
      node["rpy"].fail("angle beyond 2 pi (radians expected)");
  }
  SensorMount mount;
  mount.lever_arm = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  mount.rotation = rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  return mount;
}

}  // namespace uvms::navigation
