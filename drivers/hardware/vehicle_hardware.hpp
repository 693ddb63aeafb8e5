#pragma once

// The real devices of the vehicle, opened from the hardware YAML
// (apps/config/girona1000_hw.yaml): CAN buses by name, the Bravo and its FT
// sensor on one BPL link, the ECA arm and piston as CiA 402 drives, and the
// DroneCAN thrusters, the CP probe's meter on its serial line (or UDP).
// Every section is optional, so a bench set-up can open just the device on
// the table. The same Device interfaces as drivers/sim. The file's
// `navigation_sensors:` wires are validated here but opened by the
// navigation (navigation_wiring.hpp).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/can_bus.hpp"
#include "drivers/can/cia402_joints.hpp"
#include "drivers/can/dronecan_thrusters.hpp"
#include "drivers/cp/cp_meter_driver.hpp"
#include "drivers/serial/bpl_link.hpp"
#include "drivers/serial/bravo_arm.hpp"
#include "drivers/serial/bravo_ft_sensor.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::drivers {

/// Owner of the opened transports and devices.
struct VehicleHardware {
  std::map<std::string, std::shared_ptr<CanBus>> can_buses;
  std::shared_ptr<bpl::Link> bravo_link;
  std::unique_ptr<BravoArm> bravo;
  std::unique_ptr<BravoFtSensor> bravo_ft;
  std::unique_ptr<Cia402Joints> eca_arm;
  std::unique_ptr<Cia402Joints> eca_piston;
  std::unique_ptr<DroneCanThrusters> thrusters;
  std::unique_ptr<ByteTransport> cp_transport;
  std::unique_ptr<CpMeterDriver> cp_meter;

  /// Every opened device, in a fixed order (thrusters, eca_arm, eca_piston,
  /// bravo, bravo_ft, cp_meter).
  std::vector<Device*> devices() const;
};

/// Validates the whole file first (a bad file opens nothing), then opens the
/// transports. Throws ConfigError (file:line:col and key) or TransportError.
VehicleHardware openVehicleHardware(const ConfigNode& root, const Model& model);

}  // namespace uvms::drivers
