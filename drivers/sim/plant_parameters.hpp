#pragma once

// Everything the simulator needs to know about the vehicle as a physical
// object: integration step, mass, buoyancy and hydrodynamics, thrusters,
// servo response, contact and magnet mechanics, sensor rates and the true
// camera. Read from apps/config/sim/girona1000_plant.yaml, whose comments
// give the source of every figure or mark it as an estimate. The plant is
// the world, not the controller's mirror: where it starts from a figure the
// controller also uses (the URDF's masses, the thrusters' calibration, the
// camera's calibration), the file says how the real vehicle differs from it
// (mass_scale, ThrusterMismatch, CameraError, the F/T sensor's scale), by
// amounts a real vehicle shows.

#include <string>

#include <Eigen/Core>

#include "drivers/sim/camera_error.hpp"
#include "drivers/sim/collision_geometry.hpp"
#include "drivers/sim/magnet.hpp"
#include "drivers/sim/mass_properties.hpp"
#include "drivers/sim/navigation_sensor_parameters.hpp"
#include "drivers/sim/penalty_contact.hpp"
#include "drivers/sim/thruster_model.hpp"
#include "drivers/sim/vehicle_dynamics.hpp"
#include "drivers/vision/camera_model.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"
#include "libuvms/vehicle/thruster_layout.hpp"

namespace uvms::drivers::sim {

/// How often a simulated device produces feedback and when its watchdog trips.
struct DeviceTiming {
  double rate = 100.0;   ///< [Hz] feedback rate
  double timeout = 0.1;  ///< [s] feedback age beyond which the device is in fault
};

/// Response of one servoed joint group (an arm or the piston).
struct ServoGroupParameters {
  double time_constant = 0.1;  ///< [s] see JointServoParameters
  DeviceTiming timing;
};

/// The physical plant's parameters.
struct PlantParameters {
  double physics_step = 1e-3;  ///< [s] fixed RK4 step

  BuoyancyParameters buoyancy;
  Vector6d added_mass = Vector6d::Zero();  ///< diagonal of M_A [kg, kg m^2]
  Vector6d linear_damping = Vector6d::Zero();
  Vector6d quadratic_damping = Vector6d::Zero();

  ThrusterLayout thrusters;             ///< positions, directions, the calibration
  ThrusterMismatch thruster_mismatch;   ///< how the real thrusters differ from it
  double thruster_time_constant = 0.1;  ///< [s] rotor speed lag
  double thruster_max_rpm = 1000.0;     ///< [rev/min] rotor speed at setpoint 1
  DeviceTiming thruster_timing;

  ServoGroupParameters eca;
  ServoGroupParameters bravo;
  ServoGroupParameters piston;

  ContactParameters probe_contact;
  MagnetParameters magnet;
  CollisionGeometry collision;  ///< the hull and the arm links against the structure

  DeviceTiming ft_timing;
  Vector6d ft_range = Vector6d::Constant(1e9);  ///< [N, N m] saturation per axis
  double ft_scale = 1.0;                        ///< reading / load, the sensor's gain error
  NavigationSensorParameters navigation_sensors;

  CameraModel camera;  ///< the true camera: the calibration file with its CameraError applied
  double camera_rate = 10.0;  ///< [Hz]
  /// [s] how long the robot's camera watchdog (mission::CameraHealth) waits
  /// for a frame before the camera is in fault; at least two frame periods.
  double camera_frame_timeout = 1.0;
};

/// Reads the plant YAML; paths inside it are relative to the file. Throws
/// uvms::ConfigError (file:line:col and key) on any missing, unknown,
/// malformed or out-of-range entry and when the file does not match `model`.
PlantParameters loadPlantParameters(const std::string& path, const Model& model);
/// Same, from a parsed root (e.g. after command-line overrides); relative
/// paths resolve against the directory of `root.sourceName()`.
PlantParameters loadPlantParameters(const ConfigNode& root, const Model& model);

/// Reads a configuration `{joint_name: position, ...}` naming every joint of
/// `model`'s q (and no other), each within its URDF limits; returns it in q
/// order. The plant's trim and the scenario's initial joints use it.
Eigen::VectorXd loadJointPositions(const ConfigNode& node, const Model& model);

/// The constant coefficients of the Fossen model for `plant` on `model`
/// (M_RB from the URDF at the trim configuration).
VehicleDynamicsParameters vehicleDynamicsParameters(const Model& model,
                                                    const PlantParameters& plant);

}  // namespace uvms::drivers::sim
