#pragma once

// The vehicle's devices emulated on their wires, from the hardware YAML a
// driver would open (apps/config/girona1000_hw_emulated.yaml): each slcan
// CAN bus becomes a pseudo-terminal with a symbolic link at its `device`
// path, the Bravo's UDP address and port are bound on this machine (a
// serial Bravo gets a pseudo-terminal too), and every device the file
// configures — DroneCAN ESCs, CiA 402 drives, the Bravo's joints and FT
// sensor, the CP meter, the navigation sensors its `navigation_sensors:`
// map wires — is emulated at the addresses it gives, over the simulator's
// plant. A serial meter or sensor gets a pseudo-terminal linked at its
// `device`; a UDP one sends from its `address:port` (127.0.0.1) to the
// driver's `local_port`. ESC node IDs are 20 + ESC index (the drivers
// learn them from the bus; the file does not say).

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/can_bus.hpp"
#include "drivers/serial/bpl_link.hpp"
#include "drivers/sim/emulators/device_plants.hpp"
#include "drivers/sim/emulators/emulated_device.hpp"
#include "drivers/sim/emulators/fault_schedule.hpp"
#include "drivers/sim/emulators/navigation_emulator.hpp"
#include "drivers/sim/emulators/pty_port.hpp"
#include "drivers/sim/emulators/stream_output.hpp"
#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::apps {

/// The emulated devices and their wires, over one simulator.
class EmulatedVehicle {
 public:
  /// Validates `hardware` (as openVehicleHardware does, plus: CAN buses must
  /// be slcan, the Bravo's UDP address local, a UDP meter or sensor sends
  /// from 127.0.0.1 to a fixed local_port, the DVL speaks PD0, no `ins`),
  /// then opens the wires. `navigation_sensors` is navigation.yaml's
  /// `sensors:` map (formats, latencies), rewired by the file
  /// (navigationSensorsOnHardware). Throws ConfigError (file:line:col, key)
  /// or TransportError.
  EmulatedVehicle(const ConfigNode& hardware, const Model& model, drivers::sim::Simulator& sim,
                  const ConfigNode& navigation_sensors);

  /// One tick at `now` [s]: the navigation sensors' new samples are queued
  /// on their wires, every emulated device reads, acts, transmits.
  void update(double now) noexcept;
  /// Hands the tick's commands to the simulator's devices.
  void push() noexcept;

  /// Device names and "bus:<name>" for the fault schedule.
  const drivers::emulators::FaultTargets& faultTargets() const noexcept { return targets_; }
  const std::vector<std::unique_ptr<drivers::emulators::EmulatedDevice>>& devices() const noexcept {
    return devices_;
  }
  /// The wires as JSON: each bus's pty and link, the Bravo's address, each
  /// stream's (navigation sensors, CP meter) pty and link or UDP addresses.
  void writePorts(std::ostream& out) const;
  /// Per-device traffic counters as JSON, per stream what it wrote and
  /// dropped, and the navigation samples of sensors the file does not wire.
  void writeStats(std::ostream& out) const;

 private:
  /// A talking device's wire, for the JSON.
  struct Stream {
    std::string name;
    std::string pty, link;         ///< serial: the pty and its symbolic link
    std::string udp_from, udp_to;  ///< UDP: our address and the driver's
    const drivers::emulators::StreamStats* stats = nullptr;
  };
  /// The wire of a stream: a linked pty (serial) or a UDP socket.
  static std::unique_ptr<drivers::ByteTransport> openStream(
      const drivers::ByteTransportConfig& config, Stream& stream);

  struct Bus {
    std::string name;
    drivers::emulators::PtyPort* pty = nullptr;
    std::unique_ptr<drivers::CanBus> bus;
  };
  drivers::CanBus& busNamed(const std::string& name);

  std::vector<Bus> buses_;
  std::unique_ptr<drivers::bpl::Link> bravo_link_;
  std::string bravo_wire_;
  std::unique_ptr<drivers::emulators::JointDevicePlant> bravo_plant_, eca_plant_, piston_plant_;
  std::unique_ptr<drivers::emulators::ThrusterDevicePlant> thruster_plant_;
  std::unique_ptr<drivers::emulators::ForceTorqueDevicePlant> ft_plant_;
  std::unique_ptr<drivers::emulators::NavigationEmulator> navigation_;
  std::vector<Stream> streams_;
  std::vector<std::unique_ptr<drivers::emulators::EmulatedDevice>> devices_;
  drivers::emulators::FaultTargets targets_;
};

}  // namespace uvms::apps
