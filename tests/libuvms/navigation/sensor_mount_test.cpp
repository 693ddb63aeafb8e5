#include "libuvms/navigation/sensor_mount.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uvms::navigation {
namespace {

TEST(SensorMount, RpyIsYawAfterPitchAfterRollAboutFixedAxes) {
  // Yaw 90 deg alone takes x to y; roll 90 deg alone takes y to z.
  const Eigen::Matrix3d yaw = rotationFromRpy(0.0, 0.0, M_PI / 2);
  EXPECT_TRUE((yaw * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const Eigen::Matrix3d roll = rotationFromRpy(M_PI / 2, 0.0, 0.0);
  EXPECT_TRUE((roll * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Both: roll first, then yaw (fixed axes): y -> z -> z.
  const Eigen::Matrix3d both = rotationFromRpy(M_PI / 2, 0.0, M_PI / 2);
  EXPECT_TRUE((both * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((both * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(SensorMount, RpyRoundTrips) {
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(-3.0, 1.2, -2.5),
        Eigen::Vector3d(0.0, 0.0, 3.1)}) {
    EXPECT_TRUE(rpyFromRotation(rotationFromRpy(rpy.x(), rpy.y(), rpy.z())).isApprox(rpy, 1e-12))
        << rpy.transpose();
  }
}

TEST(SensorMount, ParsesXyzAndRpy) {
  const SensorMount m = parseSensorMount(
      ConfigNode::parse("{xyz: [-0.655, 0.0, 0.436], rpy: [0.0, 0.0, 3.141592653589793]}", "t"));
  EXPECT_TRUE(m.lever_arm.isApprox(Eigen::Vector3d(-0.655, 0.0, 0.436)));
  EXPECT_TRUE((m.rotation * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_THROW(parseSensorMount(ConfigNode::parse("{xyz: [0, 0, 0], rpy: [0, 0, .nan]}", "t")),
               ConfigError);
  EXPECT_THROW(parseSensorMount(ConfigNode::parse("{xyz: [0, 0, 0]}", "t")), ConfigError);
}

}  // namespace
}  // namespace uvms::navigation
