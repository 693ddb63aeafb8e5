#include "drivers/hardware/vehicle_hardware.hpp"

#include <optional>

#include "drivers/can/can_transport_config.hpp"
#include "drivers/hardware/navigation_wiring.hpp"
#include "drivers/serial/transport_config.hpp"

namespace uvms::drivers {

std::vector<Device*> VehicleHardware::devices() const {
  std::vector<Device*> out;
  for (Device* device :
       std::initializer_list<Device*>{thrusters.get(), eca_arm.get(), eca_piston.get(), bravo.get(),
                                      bravo_ft.get(), cp_meter.get()}) {
    if (device != nullptr) {
      out.push_back(device);
    }
  }
  return out;
}

VehicleHardware openVehicleHardware(const ConfigNode& root, const Model& model) {
  // `camera` is the camera driver's (drivers/camera/open_camera.hpp), opened
  // by the vision worker, not here.
  root.expectOnly({"can_buses", "bravo", "thrusters", "eca_arm", "eca_piston", "cp_meter",
                   "navigation_sensors", "camera"});
  // Parse everything before opening anything.
  std::map<std::string, CanTransportConfig> buses;
  if (const auto node = root.optional("can_buses")) {
    for (const std::string& name : node->keys()) {
      buses[name] = parseCanTransportConfig((*node)[name]);
    }
  }
  auto busName = [&](const ConfigNode& section) {
    const std::string name = section.get<std::string>("bus");
    if (buses.count(name) == 0) {
      section["bus"].fail("no CAN bus '" + name + "' under can_buses");
    }
    return name;
  };
  std::optional<BravoConfig> bravo;
  if (const auto node = root.optional("bravo")) {
    bravo = parseBravoConfig(*node, model);
  }
  std::optional<DroneCanThrustersConfig> thrusters;
  std::string thrusters_bus;
  if (const auto node = root.optional("thrusters")) {
    thrusters = parseDroneCanThrustersConfig(*node);
    thrusters_bus = busName(*node);
  }
  std::optional<Cia402Config> eca_arm;
  std::string eca_arm_bus;
  if (const auto node = root.optional("eca_arm")) {
    eca_arm = parseCia402Config(*node, model, "eca_arm");
    eca_arm_bus = busName(*node);
  }
  std::optional<Cia402Config> eca_piston;
  std::string eca_piston_bus;
  if (const auto node = root.optional("eca_piston")) {
    eca_piston = parseCia402Config(*node, model, "eca_piston");
    eca_piston_bus = busName(*node);
  }

  std::optional<CpMeterConfig> cp_meter;
  if (const auto node = root.optional("cp_meter")) {
    cp_meter = loadCpMeterConfig(*node);
  }
  // Only checked: the navigation opens these wires itself, with navigation.yaml's
  // sensors (navigationSensorsOnHardware).
  static_cast<void>(navigationTransports(root));

  VehicleHardware hw;
  for (const auto& [name, config] : buses) {
    hw.can_buses[name] = std::make_shared<CanBus>(openCanTransport(config));
  }
  if (bravo) {
    hw.bravo_link = std::make_shared<bpl::Link>(openByteTransport(bravo->transport));
    hw.bravo = std::make_unique<BravoArm>(*bravo, hw.bravo_link);
    hw.bravo_ft = std::make_unique<BravoFtSensor>(*bravo, hw.bravo_link);
  }
  if (thrusters) {
    hw.thrusters = std::make_unique<DroneCanThrusters>(*thrusters, hw.can_buses[thrusters_bus]);
  }
  if (eca_arm) {
    hw.eca_arm = std::make_unique<Cia402Joints>(*eca_arm, hw.can_buses[eca_arm_bus]);
  }
  if (eca_piston) {
    hw.eca_piston = std::make_unique<Cia402Joints>(*eca_piston, hw.can_buses[eca_piston_bus]);
  }
  if (cp_meter) {
    hw.cp_transport = openByteTransport(cp_meter->transport);
    hw.cp_meter = std::make_unique<CpMeterDriver>(*cp_meter, *hw.cp_transport);
  }
  return hw;
}

}  // namespace uvms::drivers
