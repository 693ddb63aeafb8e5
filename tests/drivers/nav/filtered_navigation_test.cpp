#include "drivers/nav/filtered_navigation.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

using navigation::AidingSample;
using navigation::AttitudeSample;
using navigation::DepthSample;
using navigation::DvlSample;
using navigation::ImuSample;

ConfigNode navigationYaml() {
  return ConfigNode::loadFile(std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml");
}

/// Sensors of a vehicle at rest, level, heading north, 3 m deep: the test
/// decides which of them deliver.
class StillSensors final : public NavigationSensors {
 public:
  void start(double) override { ++starts; }
  void poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept override {
    if (imu_on) {
      ImuSample s;
      s.stamp = now;
      // The INS's mount (rpy pi, 0, pi): sensor z up, so gravity reads +z.
      s.specific_force = Eigen::Vector3d(0.0, 0.0, 9.81);
      (void)imu.push(s);
    }
    if (attitude_on) {
      AttitudeSample a;
      a.stamp = now;
      a.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(3.14159, Eigen::Vector3d::UnitX()) *
                                         Eigen::AngleAxisd(3.14159, Eigen::Vector3d::UnitZ()));
      (void)aiding.push(AidingSample(a));
    }
    if (depth_on) {
      // The pressure sensor sits 0.4213 m above base_link (navigation.yaml).
      (void)aiding.push(AidingSample(DepthSample{now, 3.0 - 0.4213}));
    }
    if (dvl_on) {
      DvlSample d;
      d.stamp = now;
      d.bottom_lock = true;
      d.altitude = 10.0;
      (void)aiding.push(AidingSample(d));
    }
  }
  void stop() noexcept override { ++stops; }
  bool imu_on = true, attitude_on = true, depth_on = true, dvl_on = true;
  int starts = 0, stops = 0;
};

struct Fixture : ::testing::Test {
  StillSensors sensors;
  FilteredNavigation navigation{sensors, navigationYaml()};
  double now = 0.0;
  void tick(int n = 1) {
    for (int i = 0; i < n; ++i) {
      now += 0.01;
      navigation.update(now);
    }
  }
};

TEST_F(Fixture, OfflineUntilStartedThenOkOnceValidWithEveryRequiredSource) {
  EXPECT_EQ(navigation.health().state, DeviceState::kOffline);
  navigation.start(now);
  EXPECT_EQ(sensors.starts, 1);
  EXPECT_EQ(navigation.health().state, DeviceState::kStarting);
  tick();
  ASSERT_EQ(navigation.health().state, DeviceState::kOk) << navigation.health().reason;
  EXPECT_NEAR(navigation.sample().position.z(), 3.0, 0.05);
  EXPECT_GT(navigation.sample().position_stddev, 0.0);
  EXPECT_NEAR(navigation.sample().stamp, now, 1e-12);
  navigation.stop();
  EXPECT_EQ(sensors.stops, 1);
  EXPECT_EQ(navigation.health().state, DeviceState::kOffline);
}

// The depth is required at start (navigation.yaml device.require): without
// it the device stays starting, naming it, however valid the rest is.
TEST_F(Fixture, StaysStartingWithoutARequiredSource) {
  sensors.depth_on = false;
  navigation.start(now);
  tick(100);
  EXPECT_EQ(navigation.health().state, DeviceState::kStarting);
  EXPECT_STREQ(navigation.health().reason,
               "the required depth source has delivered no accepted sample yet");
  EXPECT_TRUE(navigation.estimate().status.valid);
  sensors.depth_on = true;
  tick();
  EXPECT_EQ(navigation.health().state, DeviceState::kOk);
}

// Losing the DVL once running is not a fault: it shows as missing aiding.
// Losing the IMU is: no estimate moves without it.
TEST_F(Fixture, AMissingDvlIsReportedAndALostImuIsAFault) {
  navigation.start(now);
  tick(10);
  ASSERT_EQ(navigation.health().state, DeviceState::kOk);
  EXPECT_EQ(navigation.sample().missing_aiding & (1u << 2), 0u);
  sensors.dvl_on = false;
  tick(100);
  EXPECT_EQ(navigation.health().state, DeviceState::kOk);
  EXPECT_NE(navigation.sample().missing_aiding & (1u << 2), 0u);
  sensors.imu_on = false;
  tick(9);  // within imu_timeout (0.1 s)
  EXPECT_EQ(navigation.health().state, DeviceState::kOk);
  tick(2);
  EXPECT_EQ(navigation.health().state, DeviceState::kFault);
  EXPECT_NE(std::string(navigation.health().reason).find("no IMU sample"), std::string::npos);
}

TEST_F(Fixture, UnknownRequiredSourcesAreNamedInTheError) {
  const ConfigNode bad =
      ConfigNode::parse("{require: [attitude, sonar], imu_timeout: 0.1}", "navigation.yaml");
  try {
    (void)FilteredNavigationConfig::fromConfig(bad);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown aiding source 'sonar'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("navigation.yaml"), std::string::npos) << e.what();
  }
}

TEST_F(Fixture, UpdateAllocatesNothing) {
  navigation.start(now);
  tick(5);
  const uvms::testing::AllocationCounter counter;
  tick(200);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
