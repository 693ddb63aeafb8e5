#pragma once

// Configuration of a group of CiA 402 drives (the ECA arm's four joints in
// profile velocity mode, or the magnet piston in profile position mode),
// from the `eca_arm:` / `eca_piston:` sections of the hardware YAML.

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/common/device_joint_config.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::drivers {

/// One drive: `id` is its CANopen node ID (1..127), and its encoder units map
/// to the joint as q = direction * counts / counts_per_unit + offset.
/// Position commands are clamped to [lower, upper], velocities to velocity_limit.
struct Cia402JointConfig : DeviceJointConfig {
  double counts_per_unit = 1.0;           ///< position counts per rad (or per m)
  double velocity_counts_per_unit = 1.0;  ///< velocity units per rad/s (or m/s)
};

/// A drive group.
struct Cia402Config {
  std::string device_name;                ///< "eca_arm", "eca_piston"
  bool position_mode = false;             ///< profile position (piston) instead of profile velocity
  std::vector<Cia402JointConfig> joints;  ///< in command order
  double heartbeat_period = 0.1;          ///< [s] written to the drives' 0x1017
  double heartbeat_timeout = 0.35;        ///< [s] consumer timeout
  double feedback_period = 0.01;          ///< [s] TPDO event timer
  double feedback_timeout = 0.1;          ///< [s] without TPDOs -> fault
  double sdo_timeout = 0.1;               ///< [s] per SDO request
  double start_timeout = 5.0;             ///< [s] to reach Operation Enabled
  double acceleration = 1.0;              ///< [rad/s^2 or m/s^2] profile acceleration/deceleration
  double profile_velocity = 0.0;          ///< [rad/s or m/s] position mode travel speed
};

/// Reads a section; joints must exist in `model` (revolute for velocity
/// mode, any movable joint for position mode). Throws ConfigError.
Cia402Config parseCia402Config(const ConfigNode& node, const Model& model,
                               const std::string& device_name);

}  // namespace uvms::drivers
