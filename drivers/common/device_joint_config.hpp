#pragma once

// The part of a joint device's configuration that every driver reads the
// same way: the `joints:` list of its section in the hardware YAML, one entry
// per joint in the device's command order,
//   joints:
//     - {name: bravo_joint1, device_id: 0x07, direction: -1, offset: 0.5, ...}
// each naming the Model joint it drives and its address on the bus. That
// order is the order of JointDevice::jointNames(), of its feedback and of its
// commands; the device bridge maps it onto the Model by name.

#include <cstdint>
#include <string>
#include <vector>

#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::drivers {

/// One joint of a device, with the Model's limits for it.
struct DeviceJointConfig {
  std::string name;     ///< Model (URDF) joint name
  std::uint8_t id = 0;  ///< its address: BPL device ID or CANopen node ID
  /// q_model = direction * q_device + offset
  double direction = 1.0;
  double offset = 0.0;          ///< [rad] or [m]
  double lower = 0.0;           ///< [rad] or [m], from the Model
  double upper = 0.0;           ///< [rad] or [m], from the Model
  double velocity_limit = 0.0;  ///< [rad/s] or [m/s], from the Model
};

/// What a driver accepts in its list.
struct DeviceJointRules {
  std::string id_key;         ///< "device_id", "node_id"
  int id_min = 1;             ///< smallest valid address
  int id_max = 1;             ///< largest valid address
  double max_offset = 0.0;    ///< |offset| at most [rad] or [m]
  bool revolute_only = true;  ///< false: any joint that moves (prismatic too)
  /// Keys of an entry that the driver reads itself, beside name, the address,
  /// direction and offset.
  std::vector<std::string> driver_keys;
};

/// Reads `section["joints"]`: at least one entry; each name a Model joint of
/// the allowed kind, listed once; addresses in range and unique; direction
/// 1 or -1 (default 1), offset within the rule (default 0). Any other key is
/// refused. Errors are ConfigErrors naming file, line and key.
std::vector<DeviceJointConfig> readDeviceJoints(const ConfigNode& section, const Model& model,
                                                const DeviceJointRules& rules);

}  // namespace uvms::drivers
