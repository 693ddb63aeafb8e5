// navigationSensorsOnHardware: the hardware file's `navigation_sensors:`
// replaces only the transports of the sensors navigation.yaml configures,
// and anything else there is an error naming the file, line and key.

#include "drivers/hardware/navigation_wiring.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

const char* kSensors =
    "sensors:\n"
    "  dvl:\n"
    "    transport: {type: serial, device: /dev/ttyDVL, baud: 115200}\n"
    "    format: pd0\n"
    "    latency: 0.05\n"
    "    beam_angle: 25.0\n"
    "  depth:\n"
    "    transport: {type: serial, device: /dev/ttyDEPTH, baud: 9600}\n"
    "    format: nmea\n"
    "    latency: 0.02\n"
    "    water_density: 1025.0\n"
    "    atmospheric_pressure: 101325.0\n";

ConfigNode sensors() {
  return ConfigNode::parse(kSensors, "navigation.yaml")["sensors"];
}

std::string errorOf(const std::string& hardware) {
  try {
    static_cast<void>(
        navigationSensorsOnHardware(sensors(), ConfigNode::parse(hardware, "hw.yaml")));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(NavigationWiring, WithoutTheMapTheSensorsKeepTheirTransports) {
  const NavSensorsConfig c =
      navigationSensorsOnHardware(sensors(), ConfigNode::parse("{}", "hw.yaml"));
  EXPECT_EQ(c.dvl->link.transport.device, "/dev/ttyDVL");
  EXPECT_EQ(c.depth->link.transport.device, "/dev/ttyDEPTH");
  EXPECT_TRUE(navigationTransports(ConfigNode::parse("{}", "hw.yaml")).empty());
}

TEST(NavigationWiring, ANamedSensorGetsTheFilesTransportAndKeepsTheRest) {
  const ConfigNode hw = ConfigNode::parse(
      "navigation_sensors:\n"
      "  depth: {type: udp, address: 127.0.0.1, port: 5602, local_port: 5601}\n",
      "hw.yaml");
  const NavSensorsConfig c = navigationSensorsOnHardware(sensors(), hw);
  EXPECT_EQ(c.depth->link.transport.type, ByteTransportConfig::Type::kUdp);
  EXPECT_EQ(c.depth->link.transport.port, 5602);
  EXPECT_EQ(c.depth->link.transport.local_port, 5601);
  EXPECT_DOUBLE_EQ(c.depth->link.latency, 0.02);
  EXPECT_DOUBLE_EQ(c.depth->water_density, 1025.0);
  EXPECT_EQ(c.dvl->link.transport.device, "/dev/ttyDVL");  // not named: unchanged
  const auto wires = navigationTransports(hw);
  ASSERT_EQ(wires.size(), 1U);
  EXPECT_EQ(wires[0].first, "depth");
}

TEST(NavigationWiring, ASensorTheNavigationDoesNotConfigureIsAnErrorAtItsLine) {
  const std::string e = errorOf(
      "navigation_sensors:\n"
      "  dvl: {type: serial, device: /tmp/dvl, baud: 115200}\n"
      "  gps: {type: serial, device: /tmp/gps, baud: 9600}\n");
  EXPECT_NE(e.find("hw.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("navigation_sensors.gps"), std::string::npos) << e;
  EXPECT_NE(e.find("configures: dvl, depth"), std::string::npos) << e;
}

TEST(NavigationWiring, AnUnknownSensorOrAMalformedTransportIsAnErrorAtItsKey) {
  const std::string unknown = errorOf("navigation_sensors:\n  sonar: {type: serial, device: /x}\n");
  EXPECT_NE(unknown.find("hw.yaml:2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key 'sonar'"), std::string::npos) << unknown;
  const std::string baud =
      errorOf("navigation_sensors:\n  dvl: {type: serial, device: /x, baud: 12345}\n");
  EXPECT_NE(baud.find("hw.yaml:2:"), std::string::npos) << baud;
  EXPECT_NE(baud.find("navigation_sensors.dvl.baud"), std::string::npos) << baud;
  const std::string type = errorOf("navigation_sensors:\n  dvl: {type: carrier_pigeon}\n");
  EXPECT_NE(type.find("expected 'serial' or 'udp'"), std::string::npos) << type;
  const std::string list = errorOf("navigation_sensors: [dvl]\n");
  EXPECT_NE(list.find("hw.yaml:1:"), std::string::npos) << list;
}

// The emulated set-up serves every sensor navigation.yaml configures at
// /tmp/uvms_emulator/<name>, at navigation.yaml's baud.
TEST(NavigationWiring, TheEmulatedHardwareWiresEverySensorOfTheNavigation) {
  const ConfigNode navigation =
      ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/navigation.yaml")["sensors"];
  const ConfigNode hw =
      ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000_hw_emulated.yaml");
  const NavSensorsConfig vehicle = NavSensorsConfig::fromConfig(navigation);
  const NavSensorsConfig emulated = navigationSensorsOnHardware(navigation, hw);
  int wired = 0;
  for (int i = 0; i < kNavStreamCount; ++i) {
    const auto stream = static_cast<NavStream>(i);
    if (vehicle.link(stream) == nullptr) {
      continue;
    }
    const ByteTransportConfig& t = emulated.link(stream)->transport;
    EXPECT_EQ(t.type, ByteTransportConfig::Type::kSerial);
    EXPECT_EQ(t.device, std::string("/tmp/uvms_emulator/") + navStreamName(stream));
    EXPECT_EQ(t.baud, vehicle.link(stream)->transport.baud) << navStreamName(stream);
    ++wired;
  }
  EXPECT_EQ(wired, 5);
  EXPECT_EQ(navigationTransports(hw).size(), 5U);
}

}  // namespace
}  // namespace uvms::drivers
