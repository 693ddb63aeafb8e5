#pragma once

// A test-only truth generator for the navigation filter: a smooth 3-D
// trajectory integrated with the same discrete kinematics the filter
// assumes (so any inconsistency the tests see is the filter's), and the
// noisy samples each sensor would report, drawn with the noise the filter
// is configured with.

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "libuvms/navigation/navigation_filter.hpp"

namespace uvms::navigation::testing {

/// A filter configuration with the Girona1000's mounts (apps/config/navigation.yaml)
/// and noise large enough that linearization, not rounding, is what is tested.
inline NavigationFilterConfig testConfig() {
  NavigationFilterConfig c;
  c.gyro_noise = 2e-4;
  c.accel_noise = 2e-3;
  c.gyro_bias_walk = 2e-5;
  c.imu_mount.rotation = rotationFromRpy(3.14159265358979, 0.0, 3.14159265358979);
  c.imu_mount.lever_arm = {0.249, 0.377, -0.284};
  c.dvl.mount.rotation = rotationFromRpy(0.0, 0.0, 3.14159265358979);
  c.dvl.mount.lever_arm = {-0.655, 0.0, 0.436};
  c.depth.mount.lever_arm = {-0.4561, 0.35, -0.4213};
  c.position.mount.lever_arm = {-0.455, -0.35, -0.754};
  c.attitude.mount = c.imu_mount;
  c.dvl.gate = c.attitude.gate = 16.27;
  c.depth.gate = c.heading.gate = 10.83;
  c.position.gate = 13.82;
  c.initial_position_stddev = 0.5;
  c.initial_velocity_stddev = 0.1;
  c.initial_attitude_stddev = 0.02;
  c.initial_gyro_bias_stddev = 2e-3;
  c.initial_accel_bias_stddev = 5e-3;
  c.accel_bias_walk = 1e-4;
  return c;
}

inline Eigen::Quaterniond rotationVector(const Eigen::Vector3d& v) {
  const double a = v.norm();
  return a < 1e-15 ? Eigen::Quaterniond::Identity()
                   : Eigen::Quaterniond(Eigen::AngleAxisd(a, v / a));
}

/// Truth and sensor samples of one dive, seeded.
class SimulatedDive {
 public:
  SimulatedDive(const NavigationFilterConfig& config, unsigned seed) : c_(config), rng_(seed) {
    truth.position = {2.0, -1.0, 10.0};
    truth.velocity = {0.3, 0.1, 0.0};
    truth.orientation = rotationVector({0.05, -0.03, 0.7});
    for (int i = 0; i < 3; ++i)
      truth.gyro_bias[i] = c_.initial_gyro_bias_stddev * gauss();
    for (int i = 0; i < 3; ++i)
      truth.accel_bias[i] = c_.initial_accel_bias_stddev * gauss();
  }

  /// The filter's starting point: truth plus an error drawn from `covariance`.
  NavigationState perturbedStart(const ErrorCovariance& covariance) {
    const Eigen::LLT<ErrorCovariance> llt(covariance);
    Eigen::Matrix<double, kErrorStateDim, 1> n;
    for (int i = 0; i < kErrorStateDim; ++i)
      n[i] = gauss();
    const Eigen::Matrix<double, kErrorStateDim, 1> e = llt.matrixL() * n;
    NavigationState s = truth;
    s.position -= e.segment<3>(0);
    s.velocity -= e.segment<3>(3);
    s.orientation = rotationVector(-e.segment<3>(6)) * truth.orientation;
    s.gyro_bias -= e.segment<3>(9);
    s.accel_bias -= e.segment<3>(12);
    return s;
  }

  /// The body's true angular rate and NED acceleration at time t.
  Eigen::Vector3d rate(double at) const {
    return {0.03 * std::sin(0.3 * at), 0.02 * std::cos(0.2 * at),
            yaw_rate + 0.05 * std::sin(0.1 * at)};
  }
  Eigen::Vector3d acceleration(double at) const {
    return accel_scale * Eigen::Vector3d(0.05 * std::sin(0.2 * at), 0.05 * std::cos(0.15 * at),
                                         0.02 * std::sin(0.1 * at));
  }

  /// Advances the truth by dt and returns the IMU sample of that step.
  ImuSample step(double dt) {
    const Eigen::Vector3d omega = rate(t);
    const Eigen::Vector3d a = acceleration(t);
    const Eigen::Matrix3d r = truth.orientation.toRotationMatrix();
    const Eigen::Matrix3d sensor_from_body = c_.imu_mount.rotation.transpose();
    ImuSample imu;
    imu.angular_velocity = sensor_from_body * (omega + truth.gyro_bias) + c_.gyro_noise * gauss3();
    // At the IMU, off base_link by its lever arm l: the tangential and
    // centripetal accelerations add (alpha from the rate's derivative).
    const Eigen::Vector3d& l = c_.imu_mount.lever_arm;
    const Eigen::Vector3d alpha = (rate(t + 1e-6) - rate(t - 1e-6)) / 2e-6;
    const Eigen::Vector3d body_force = r.transpose() * (a - Eigen::Vector3d(0, 0, c_.gravity)) +
                                       alpha.cross(l) + omega.cross(omega.cross(l));
    imu.specific_force =
        sensor_from_body * (body_force + truth.accel_bias) + c_.accel_noise * gauss3();
    truth.position += truth.velocity * dt + 0.5 * a * dt * dt;
    truth.velocity += a * dt;
    truth.orientation = (truth.orientation * rotationVector(omega * dt)).normalized();
    truth.gyro_bias += c_.gyro_bias_walk * std::sqrt(dt) * gauss3();
    truth.accel_bias += c_.accel_bias_walk * std::sqrt(dt) * gauss3();
    last_rate = omega;
    t += dt;
    imu.stamp = t;
    return imu;
  }

  AttitudeSample attitude() {
    const Eigen::Vector3d n(c_.roll_pitch_stddev * gauss(), c_.roll_pitch_stddev * gauss(),
                            c_.attitude_heading_stddev * gauss());
    const Eigen::Quaterniond body = rotationVector(n) * truth.orientation;
    return {t, body * Eigen::Quaterniond(c_.attitude.mount.rotation)};
  }
  DvlSample dvl() {
    const SensorMount& m = c_.dvl.mount;
    const Eigen::Vector3d body_v = truth.orientation.conjugate() * truth.velocity;
    DvlSample s;
    s.stamp = t;
    s.velocity = m.rotation.transpose() * (body_v + last_rate.cross(m.lever_arm)) +
                 c_.dvl_velocity_stddev * gauss3();
    s.bottom_lock = true;
    s.altitude = 5.0;
    return s;
  }
  DepthSample depth() {
    const Eigen::Vector3d arm = truth.orientation * c_.depth.mount.lever_arm;
    return {t, truth.position.z() + arm.z() + c_.depth_stddev * gauss()};
  }
  PositionFixSample fix(double stddev) {
    PositionFixSample s;
    s.stamp = t;
    s.position =
        truth.position + truth.orientation * c_.position.mount.lever_arm + stddev * gauss3();
    s.stddev = Eigen::Vector3d::Constant(stddev);
    s.has_down = true;
    return s;
  }

  /// [dp, dv, dtheta, dbg, dba] of an estimate, in the filter's error convention.
  Eigen::Matrix<double, kErrorStateDim, 1> error(const NavigationState& estimate) const {
    Eigen::Matrix<double, kErrorStateDim, 1> e;
    e.segment<3>(0) = truth.position - estimate.position;
    e.segment<3>(3) = truth.velocity - estimate.velocity;
    const Eigen::AngleAxisd aa(truth.orientation * estimate.orientation.conjugate());
    e.segment<3>(6) = std::remainder(aa.angle(), 2.0 * M_PI) * aa.axis();
    e.segment<3>(9) = truth.gyro_bias - estimate.gyro_bias;
    e.segment<3>(12) = truth.accel_bias - estimate.accel_bias;
    return e;
  }

  double gauss() { return normal_(rng_); }
  Eigen::Vector3d gauss3() { return {gauss(), gauss(), gauss()}; }

  NavigationState truth;
  double t = 0.0;
  double yaw_rate = 0.0;     ///< [rad/s] added to the yaw rate
  double accel_scale = 1.0;  ///< scales the trajectory's acceleration
  Eigen::Vector3d last_rate = Eigen::Vector3d::Zero();

 private:
  NavigationFilterConfig c_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace uvms::navigation::testing
