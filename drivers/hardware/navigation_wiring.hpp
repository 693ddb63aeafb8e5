#pragma once

// Where the navigation sensors' wires come from on one set-up. How each
// sensor speaks (format, latency, the GPS origin...) is the vehicle's
// navigation configuration (navigation.yaml's `sensors:` map); which serial
// device or UDP address carries it belongs to the set-up, so the hardware
// file may name it in an optional map beside its other devices:
//
//   navigation_sensors:
//     dvl: {type: serial, device: /tmp/uvms_emulator/dvl, baud: 115200}
//     gps: {type: udp, address: 127.0.0.1, port: 5602, local_port: 5601}
//
// keys from imu, dvl, ahrs, gps, depth, ins; values `transport:` maps
// (drivers/serial/transport_config.hpp). A sensor the map does not name
// keeps navigation.yaml's transport.

#include <string>
#include <utility>
#include <vector>

#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/serial/transport_config.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// The transports of the hardware file's `navigation_sensors:` map in file
/// order (empty without one). A key that is not a navigation sensor's name
/// or a malformed transport is a ConfigError naming file:line:col.
[[nodiscard]] std::vector<std::pair<std::string, ByteTransportConfig>> navigationTransports(
    const ConfigNode& hardware_root);

/// The navigation sensors of `sensors` (navigation.yaml's `sensors:` map) on the wires of the
/// hardware file `hardware_root`: a sensor named in its optional `navigation_sensors:` map has its
/// transport replaced; a name there that `sensors` does not configure, or a malformed transport, is
/// a ConfigError naming file:line:col.
[[nodiscard]] NavSensorsConfig navigationSensorsOnHardware(const ConfigNode& sensors,
                                                           const ConfigNode& hardware_root);

}  // namespace uvms::drivers
