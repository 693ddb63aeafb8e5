#include "drivers/nav/nav_sensor_config.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

TEST(NavSensorsConfig, LoadsTheVehicleFile) {
  const ConfigNode root =
      ConfigNode::loadFile(std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml");
  const NavSensorsConfig c = NavSensorsConfig::fromConfig(root["sensors"]);
  ASSERT_TRUE(c.imu && c.dvl && c.ahrs && c.gps && c.depth);
  EXPECT_EQ(c.imu->link.format, NavFormat::kVnymr);
  EXPECT_EQ(c.imu->link.transport.baud, 460800);
  EXPECT_FALSE(c.imu->attitude);
  EXPECT_EQ(c.dvl->link.format, NavFormat::kPd0);
  EXPECT_DOUBLE_EQ(c.dvl->beam_angle_deg, 25.0);
  EXPECT_EQ(c.gps->link.transport.type, ByteTransportConfig::Type::kSerial);
  EXPECT_DOUBLE_EQ(c.gps->fix_stddev, 0.25);
  EXPECT_DOUBLE_EQ(c.depth->water_density, 1025.0);
}

void expectError(const std::string& text, const std::string& fragment) {
  try {
    (void)NavSensorsConfig::fromConfig(ConfigNode::parse(text, "s.yaml"));
    ADD_FAILURE() << "accepted " << text;
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("s.yaml:"));
  }
}

TEST(NavSensorsConfig, RejectsBadEntries) {
  const std::string udp = "transport: {type: udp, address: 127.0.0.1, port: 5000}";
  expectError("dvl: {" + udp + ", format: nmea, latency: 0.1, beam_angle: 25}", "pd0 or pd6");
  expectError("ahrs: {" + udp + ", format: pd0, latency: 0.1}", "expected nmea");
  expectError("ahrs: {" + udp + ", format: nmea, latency: 5}", "ahrs.latency");
  expectError("ahrs: {" + udp + ", format: nmea}", "latency");
  expectError("gps: {" + udp + ", format: nmea, latency: 0.1, fix_stddev: 1}", "origin");
  expectError("usbl: {}", "usbl");
  expectError("imu: {" + udp + ", format: nmea, latency: 0.01, attitude: true}", "expected vnymr");
  expectError("imu: {" + udp + ", format: vnymr, latency: 0.01}", "attitude");
  expectError("imu: {" + udp + ", format: vnymr, latency: 0.01, attitude: 2}", "true or false");
  const NavSensorsConfig imu = NavSensorsConfig::fromConfig(ConfigNode::parse(
      "imu: {" + udp + ", format: vnymr, latency: 0.01, attitude: true}", "s.yaml"));
  ASSERT_TRUE(imu.imu);
  EXPECT_TRUE(imu.imu->attitude);
  EXPECT_DOUBLE_EQ(imu.imu->link.latency, 0.01);
  expectError(
      "ins: {" + udp + ", format: nmea, latency: 0.1, origin: {latitude: 41, longitude: 2}}",
      "timeout");
  const NavSensorsConfig ins = NavSensorsConfig::fromConfig(ConfigNode::parse(
      "ins: {" + udp +
          ", format: nmea, latency: 0.1, origin: {latitude: 41, longitude: 2}, timeout: 0.5}",
      "s.yaml"));
  ASSERT_TRUE(ins.ins);
  EXPECT_DOUBLE_EQ(ins.ins->timeout, 0.5);
  EXPECT_DOUBLE_EQ(ins.ins->origin_latitude, 41.0);
}

}  // namespace
}  // namespace uvms::drivers
