#include "libuvms/navigation/navigation_filter_config.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace uvms::navigation {
namespace {

const std::string kConfigPath = std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml";

TEST(NavigationFilterConfig, LoadsTheVehicleFileWithItsCitedFigures) {
  const NavigationFilterConfig c = NavigationFilterConfig::loadFile(kConfigPath);
  EXPECT_DOUBLE_EQ(c.imu_period, 0.01);
  EXPECT_DOUBLE_EQ(c.gyro_noise, 1.745e-5);
  EXPECT_DOUBLE_EQ(c.accel_noise, 5.0e-4);
  // DVL 0.655 m behind base_link, 0.65 m below the hull origin, turned 180
  // degrees about z: its x axis points aft.
  EXPECT_NEAR(c.dvl.mount.lever_arm.x(), -0.655, 1e-12);
  EXPECT_NEAR(c.dvl.mount.lever_arm.z(), 0.436, 1e-12);
  EXPECT_NEAR((c.dvl.mount.rotation * Eigen::Vector3d::UnitX()).x(), -1.0, 1e-5);
  EXPECT_DOUBLE_EQ(c.dvl.gate, 16.27);
  EXPECT_DOUBLE_EQ(c.depth.timeout, 1.0);
}

// The vehicle file with one line replaced, parsed from text.
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream file(kConfigPath);
  std::stringstream buffer;
  buffer << file.rdbuf();
  std::string text = buffer.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expectError(const std::string& text, const std::string& fragment) {
  try {
    NavigationFilterConfig::fromConfig(ConfigNode::parse(text, "nav.yaml")["filter"]);
    ADD_FAILURE() << "accepted: " << fragment;
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("nav.yaml:"));
  }
}

TEST(NavigationFilterConfig, RejectsUnknownMissingAndOutOfRangeKeys) {
  expectError(variant("gravity: 9.81", "gravity: 9.81\n  gravty: 9.8"), "gravty");
  expectError(variant("gravity: 9.81", "gravity: 12"), "filter.gravity");
  expectError(variant("velocity_stddev: 0.01", "velocity_stdev: 0.01"), "velocity_stdev");
  expectError(variant("timeout: 0.5", "timeout: -1"), "filter.dvl.timeout");
  expectError(variant("gate: 10.83", "gate: 0.5"), "gate");
}

TEST(NavigationFilterConfig, RejectsBadMounts) {
  expectError(variant("xyz: [-0.655, 0.0, 0.436]", "xyz: [-0.655, 0.0]"), "filter.dvl.mount.xyz");
  expectError(variant("xyz: [-0.655, 0.0, 0.436]", "xyz: [-65.5, 0.0, 0.436]"), "10 m");
  expectError(variant("rpy: [0.0, 0.0, 3.14159]}\n    timeout: 0.5",
                      "rpy: [0.0, 0.0, 180]}\n    timeout: 0.5"),
              "radians");
}

}  // namespace
}  // namespace uvms::navigation
