// The hardware factory: the shipped girona1000_hw.yaml is valid, a bad file
// is rejected before any transport opens, and a bench file (slcan on a pty,
// the Bravo and the CP meter on UDP) opens every device, leaving the
// navigation sensors' wires it names to the navigation.

#include "drivers/hardware/vehicle_hardware.hpp"

#include <pty.h>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "drivers/serial/transport_error.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms::drivers {
namespace {

TEST(VehicleHardware, ShippedConfigurationIsValid) {
  const auto root = ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000_hw.yaml");
  try {
    openVehicleHardware(root, uvms::testing::girona1000());
    SUCCEED() << "this machine has can0/can1";
  } catch (const TransportError& e) {
    // Validation passed; only opening the SocketCAN interfaces can fail here.
    EXPECT_NE(std::string(e.what()).find("socketcan"), std::string::npos) << e.what();
  }
}

TEST(VehicleHardware, BadFilesAreRejectedBeforeOpeningAnything) {
  auto open = [](const std::string& yaml) {
    return openVehicleHardware(ConfigNode::parse(yaml, "hw.yaml"), uvms::testing::girona1000());
  };
  try {
    open(
        "can_buses: {arm: {type: slcan, device: /dev/does-not-exist}}\n"
        "eca_arm: {bus: vehicle, mode: velocity, acceleration: 1, joints: "
        "[{name: eca_joint1, node_id: 1, counts_per_unit: 1}]}\n");
    FAIL() << "accepted an unknown bus";
  } catch (const ConfigError& e) {
    // A ConfigError, not the TransportError the missing device would give.
    EXPECT_NE(std::string(e.what()).find("eca_arm.bus"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no CAN bus 'vehicle'"), std::string::npos);
  }
  EXPECT_THROW(open("thrusterz: {}\n"), ConfigError);
  EXPECT_THROW(open("navigation_sensors: {sonar: {type: serial, device: /dev/ttyS0}}\n"),
               ConfigError);
  EXPECT_THROW(open("navigation_sensors: {dvl: {type: udp, address: 127.0.0.1}}\n"), ConfigError);
  EXPECT_THROW(open("can_buses: {v: {type: carrier_pigeon}}\n"), ConfigError);
}

TEST(VehicleHardware, BenchFileOpensEveryDevice) {
  int master = -1;
  int slave = -1;
  char name[256] = {};
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  const std::string yaml = std::string("can_buses: {arm: {type: slcan, device: ") + name +
                           ", bitrate: 500000}}\n"
                           "thrusters: {bus: arm, node_id: 100, status_timeout: 0.5, escs: "
                           "[{esc_index: 0}, {esc_index: 1}]}\n"
                           "eca_piston: {bus: arm, mode: position, acceleration: 0.05, "
                           "profile_velocity: 0.01, joints: [{name: eca_piston, node_id: 5, "
                           "counts_per_unit: 1000}]}\n"
                           "bravo: {transport: {type: udp, address: 127.0.0.1, port: 6789}, "
                           "watchdog_timeout: 0.1, joints: [{name: bravo_joint1, device_id: 7}], "
                           "ft_sensor: {}}\n"
                           "cp_meter: {transport: {type: udp, address: 127.0.0.1, port: 6790}, "
                           "reference_electrode: Ag/AgCl/seawater, line: {address: --XDR, "
                           "fields: [U, '{potential}', V, CP], unit: V}, watchdog_timeout: 2, "
                           "start_timeout: 5}\n"
                           // Validated, not opened here (the navigation opens it).
                           "navigation_sensors: {dvl: {type: serial, device: /dev/does-not-exist, "
                           "baud: 115200}}\n";
  {
    VehicleHardware hw =
        openVehicleHardware(ConfigNode::parse(yaml, "bench.yaml"), uvms::testing::girona1000());
    const auto devices = hw.devices();
    ASSERT_EQ(devices.size(), 5U);
    EXPECT_STREQ(devices[0]->name(), "thrusters");
    EXPECT_STREQ(devices[1]->name(), "eca_piston");
    EXPECT_STREQ(devices[2]->name(), "bravo");
    EXPECT_STREQ(devices[3]->name(), "bravo_ft");
    EXPECT_STREQ(devices[4]->name(), "cp_meter");
    EXPECT_STREQ(hw.cp_meter->referenceElectrode(), "Ag/AgCl/seawater");
    EXPECT_EQ(hw.can_buses.size(), 1U);
    EXPECT_EQ(hw.thrusters->thrusterCount(), 2);
  }
  ::close(slave);
  ::close(master);
}

}  // namespace
}  // namespace uvms::drivers
