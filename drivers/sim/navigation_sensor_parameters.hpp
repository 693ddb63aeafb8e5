#pragma once

// The simulated navigation sensors: what the vehicle carries (mounting,
// rates, latencies, the DVL's altitude range: the plant YAML) and how wrong
// each sensor is on a given run (noise, biases, scale factors: the scenario,
// so that a campaign can vary them). Every figure is in
// apps/config/sim/girona1000_plant.yaml and default_scenario.yaml with its
// source or its ESTIMATE.

#include "libuvms/navigation/sensor_mount.hpp"

namespace uvms::drivers::sim {

/// When a sensor measures and when its sample reaches the host.
struct SensorTiming {
  double rate = 1.0;     ///< [Hz]
  double latency = 0.0;  ///< [s] from the measurement to its arrival at the host
};

/// Where each navigation sensor sits and how it is read (plant YAML).
struct NavigationSensorParameters {
  navigation::SensorMount imu_mount;  ///< the INS: IMU and attitude output
  SensorTiming imu;
  navigation::SensorMount dvl_mount;
  SensorTiming dvl;
  double dvl_altitude_min = 0.5;   ///< [m] bottom lock needs an altitude in
  double dvl_altitude_max = 75.0;  ///< [m] [min, max]
  navigation::SensorMount pressure_mount;
  SensorTiming pressure;
  navigation::SensorMount gps_mount;  ///< the antenna
  SensorTiming gps;
  /// [m] the antenna has a fix only while its depth is below this (negative:
  /// out of the water).
  double gps_max_antenna_depth = -0.05;
};

/// A slowly varying error: first-order Gauss-Markov with standard deviation
/// `sigma` and correlation time `time`.
struct MarkovError {
  double sigma = 0.0;  ///< [unit of the quantity]
  double time = 60.0;  ///< [s]
};

/// How wrong the navigation sensors are on a run (scenario YAML). "bias"
/// figures are the standard deviation of a constant drawn once per run from
/// the seed; "noise" figures are white, per sample.
struct NavigationSensorErrors {
  double gyro_noise = 0.0;      ///< [rad/s] per sample, per axis
  double gyro_bias = 0.0;       ///< [rad/s] turn-on bias
  double gyro_bias_walk = 0.0;  ///< [rad/s/sqrt(s)]
  double accel_noise = 0.0;     ///< [m/s^2] per sample, per axis
  double accel_bias = 0.0;      ///< [m/s^2]

  double roll_pitch_noise = 0.0;  ///< [rad] of the INS attitude output
  MarkovError roll_pitch_drift;   ///< [rad]
  double heading_noise = 0.0;     ///< [rad]
  double heading_bias = 0.0;      ///< [rad]
  MarkovError heading_drift;      ///< [rad]

  double dvl_velocity_noise = 0.0;  ///< [m/s] per axis
  double dvl_scale_factor = 0.0;    ///< relative: measured = (1 + s) true
  double dvl_misalignment = 0.0;    ///< [rad] about the DVL's z, beyond the mount
  double dvl_altitude_noise = 0.0;  ///< [m]

  double depth_noise = 0.0;  ///< [m]
  double depth_bias = 0.0;   ///< [m]

  double gps_noise = 0.0;  ///< [m] per horizontal axis
};

}  // namespace uvms::drivers::sim
