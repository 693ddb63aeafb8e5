#include "apps/uvms_emulator/emulated_vehicle.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>

#include "apps/common/json_writer.hpp"
#include "drivers/can/can_transport_config.hpp"
#include "drivers/can/cia402_config.hpp"
#include "drivers/can/dronecan_thrusters.hpp"
#include "drivers/can/slcan_transport.hpp"
#include "drivers/serial/bravo_config.hpp"
#include "drivers/serial/udp_transport.hpp"
#include "drivers/sim/emulators/bravo_arm_emulator.hpp"
#include "drivers/sim/emulators/bravo_ft_emulator.hpp"
#include "drivers/sim/emulators/cia402_drive_emulator.hpp"
#include "drivers/sim/emulators/dronecan_esc_emulator.hpp"

namespace uvms::apps {

using namespace drivers::emulators;
using drivers::ByteTransportConfig;
using drivers::CanTransportConfig;

drivers::CanBus& EmulatedVehicle::busNamed(const std::string& name) {
  for (Bus& bus : buses_) {
    if (bus.name == name) {
      return *bus.bus;
    }
  }
  throw std::logic_error("emulator: bus '" + name + "' was validated but not opened");
}

EmulatedVehicle::EmulatedVehicle(const ConfigNode& root, const Model& model,
                                 drivers::sim::Simulator& sim) {
  root.expectOnly({"can_buses", "bravo", "thrusters", "eca_arm", "eca_piston", "camera"});
  // Everything is parsed and checked before a wire opens.
  std::vector<std::pair<std::string, CanTransportConfig>> buses;
  if (const auto node = root.optional("can_buses")) {
    for (const std::string& name : node->keys()) {
      const CanTransportConfig config = drivers::parseCanTransportConfig((*node)[name]);
      if (config.type != CanTransportConfig::Type::kSlcan) {
        (*node)[name]["type"].fail(
            "the emulator serves CAN buses as slcan on pseudo-terminals (this machine has no "
            "AF_CAN): use type: slcan with the device path the driver should open");
      }
      buses.emplace_back(name, config);
    }
  }
  auto busOf = [&](const ConfigNode& section) {
    const auto name = section.get<std::string>("bus");
    for (const auto& [bus, config] : buses) {
      if (bus == name) {
        return name;
      }
    }
    section["bus"].fail("no CAN bus '" + name + "' under can_buses");
  };
  std::optional<drivers::BravoConfig> bravo;
  if (const auto node = root.optional("bravo")) {
    bravo = drivers::parseBravoConfig(*node, model);
  }
  std::optional<drivers::DroneCanThrustersConfig> thrusters;
  std::string thrusters_bus;
  if (const auto node = root.optional("thrusters")) {
    thrusters = drivers::parseDroneCanThrustersConfig(*node);
    thrusters_bus = busOf(*node);
    if (static_cast<int>(thrusters->esc_index.size()) != sim.thrusters().thrusterCount()) {
      (*node)["escs"].fail("the plant has " + std::to_string(sim.thrusters().thrusterCount()) +
                           " thrusters, the file lists " +
                           std::to_string(thrusters->esc_index.size()) + " ESCs");
    }
  }
  std::optional<drivers::Cia402Config> eca_arm;
  std::optional<drivers::Cia402Config> eca_piston;
  std::string eca_arm_bus;
  std::string eca_piston_bus;
  if (const auto node = root.optional("eca_arm")) {
    eca_arm = drivers::parseCia402Config(*node, model, "eca_arm");
    eca_arm_bus = busOf(*node);
  }
  if (const auto node = root.optional("eca_piston")) {
    eca_piston = drivers::parseCia402Config(*node, model, "eca_piston");
    eca_piston_bus = busOf(*node);
  }

  // A pseudo-terminal linked where the driver will open it (the folder made).
  auto openPty = [](const std::string& link) {
    const std::filesystem::path folder = std::filesystem::path(link).parent_path();
    if (!folder.empty()) {
      std::filesystem::create_directories(folder);
    }
    return std::make_unique<PtyPort>(link);
  };
  for (const auto& [name, config] : buses) {
    auto pty = openPty(config.device);
    Bus bus;
    bus.name = name;
    bus.pty = pty.get();
    bus.bus = std::make_unique<drivers::CanBus>(
        std::make_unique<drivers::SlcanTransport>(std::move(pty), config.bitrate));
    buses_.push_back(std::move(bus));
  }
  auto addDevice = [&](std::unique_ptr<EmulatedDevice> device, const std::string& bus) {
    targets_[device->name()].push_back(device.get());
    targets_["all"].push_back(device.get());
    if (!bus.empty()) {
      targets_["bus:" + bus].push_back(device.get());
    }
    devices_.push_back(std::move(device));
  };
  if (thrusters) {
    thruster_plant_ = std::make_unique<ThrusterDevicePlant>(sim.thrusters());
    for (std::size_t i = 0; i < thrusters->esc_index.size(); ++i) {
      EscEmulatorConfig esc;
      esc.esc_index = static_cast<std::uint8_t>(thrusters->esc_index[i]);
      esc.node_id = static_cast<std::uint8_t>(20 + esc.esc_index);
      esc.thruster = i;
      esc.direction = thrusters->direction[i];
      addDevice(
          std::make_unique<DroneCanEscEmulator>(esc, busNamed(thrusters_bus), *thruster_plant_),
          thrusters_bus);
    }
  }
  auto addDrives = [&](const drivers::Cia402Config& config, const std::string& bus,
                       drivers::JointDevice& device, std::unique_ptr<JointDevicePlant>& plant) {
    std::vector<std::string> names;
    for (const auto& joint : config.joints) {
      names.push_back(joint.name);
    }
    plant = std::make_unique<JointDevicePlant>(device, names);
    for (std::size_t i = 0; i < config.joints.size(); ++i) {
      const drivers::Cia402JointConfig& joint = config.joints[i];
      Cia402DriveConfig drive;
      drive.node_id = joint.id;
      drive.joint = i;
      drive.direction = joint.direction;
      drive.offset = joint.offset;
      drive.counts_per_unit = joint.counts_per_unit;
      drive.velocity_counts_per_unit = joint.velocity_counts_per_unit;
      addDevice(std::make_unique<Cia402DriveEmulator>(drive, busNamed(bus), *plant), bus);
    }
  };
  if (eca_arm) {
    addDrives(*eca_arm, eca_arm_bus, sim.ecaArm(), eca_plant_);
  }
  if (eca_piston) {
    addDrives(*eca_piston, eca_piston_bus, sim.piston(), piston_plant_);
  }
  if (bravo) {
    std::unique_ptr<drivers::ByteTransport> wire;
    if (bravo->transport.type == ByteTransportConfig::Type::kUdp) {
      wire =
          std::make_unique<drivers::UdpTransport>(bravo->transport.address, bravo->transport.port);
      bravo_wire_ = bravo->transport.address + ":" + std::to_string(bravo->transport.port);
    } else {
      auto pty = openPty(bravo->transport.device);
      bravo_wire_ = pty->slavePath();
      wire = std::move(pty);
    }
    bravo_link_ = std::make_unique<drivers::bpl::Link>(std::move(wire));
    std::vector<std::string> names;
    BravoEmulatorConfig arm;
    for (std::size_t i = 0; i < bravo->joints.size(); ++i) {
      const drivers::BravoJointConfig& joint = bravo->joints[i];
      names.push_back(joint.name);
      BravoJointEmulatorConfig emulated;
      emulated.device_id = joint.id;
      emulated.joint = i;
      emulated.direction = joint.direction;
      emulated.offset = joint.offset;
      emulated.velocity_limit = joint.velocity_limit;  // ESTIMATE: the URDF's, as factory limit
      emulated.lower = joint.lower;
      emulated.upper = joint.upper;
      arm.joints.push_back(emulated);
    }
    bravo_plant_ = std::make_unique<JointDevicePlant>(sim.bravoArm(), names);
    ft_plant_ = std::make_unique<ForceTorqueDevicePlant>(sim.forceTorque());
    addDevice(std::make_unique<BravoArmEmulator>(arm, *bravo_link_, *bravo_plant_), "");
    addDevice(std::make_unique<BravoFtEmulator>(bravo->ft_device_id, *bravo_link_, *ft_plant_), "");
  }
}

void EmulatedVehicle::update(double now) noexcept {
  for (const auto& device : devices_) {
    device->update(now);
  }
}

void EmulatedVehicle::push() noexcept {
  for (JointDevicePlant* plant : {bravo_plant_.get(), eca_plant_.get(), piston_plant_.get()}) {
    if (plant != nullptr) {
      plant->push();
    }
  }
  if (thruster_plant_) {
    thruster_plant_->push();
  }
}

void EmulatedVehicle::writePorts(std::ostream& out) const {
  JsonWriter json(out);
  json.beginObject();
  json.key("can_buses").beginObject();
  for (const Bus& bus : buses_) {
    json.key(bus.name).beginObject();
    json.key("pty").value(bus.pty->slavePath());
    json.key("link").value(bus.pty->linkPath());
    json.endObject();
  }
  json.endObject();
  if (bravo_link_) {
    json.key("bravo").value(bravo_wire_);
  }
  std::vector<std::string> names;
  for (const auto& device : devices_) {
    names.emplace_back(device->name());
  }
  json.key("devices").value(names);
  json.endObject();
  out << '\n';
}

void EmulatedVehicle::writeStats(std::ostream& out) const {
  JsonWriter json(out);
  json.beginObject();
  json.key("devices").beginArray();
  for (const auto& device : devices_) {
    const EmulatorStats& s = device->stats();
    json.beginObject();
    json.key("name").value(device->name());
    json.key("received").value(static_cast<double>(s.received));
    json.key("sent").value(static_cast<double>(s.sent));
    json.key("suppressed").value(static_cast<double>(s.suppressed));
    json.key("corrupted").value(static_cast<double>(s.corrupted));
    json.key("late_dropped").value(static_cast<double>(s.late_dropped));
    json.endObject();
  }
  json.endArray();
  json.endObject();
  out << '\n';
}

}  // namespace uvms::apps
