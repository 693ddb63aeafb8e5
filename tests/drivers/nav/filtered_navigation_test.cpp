#include "drivers/nav/filtered_navigation.hpp"

#include <fstream>
#include <sstream>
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
using navigation::PositionFixSample;

const std::string kNavigationYaml = std::string(UVMS_SOURCE_DIR) + "/apps/config/navigation.yaml";

ConfigNode navigationYaml() {
  return ConfigNode::loadFile(kNavigationYaml);
}

/// navigation.yaml without the sensors `names` in its `sensors:` map.
ConfigNode navigationYamlWithout(const std::vector<std::string>& names) {
  std::ifstream in(kNavigationYaml);
  std::ostringstream out;
  bool in_sensors = false, skipping = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') {
      in_sensors = line == "sensors:";
    }
    if (in_sensors && line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ' &&
        line[2] != '#') {
      skipping = false;
      for (const std::string& name : names) {
        skipping = skipping || line.compare(2, name.size() + 1, name + ":") == 0;
      }
    }
    if (!skipping) {
      out << line << '\n';
    }
  }
  return ConfigNode::parse(out.str(), "navigation.yaml");
}

std::vector<std::string> namesOf(const std::vector<const Device*>& devices) {
  std::vector<std::string> names;
  for (const Device* d : devices) {
    names.emplace_back(d->name());
  }
  return names;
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
      d.bottom_lock = dvl_lock;
      d.altitude = dvl_lock ? 10.0 : 0.0;
      (void)aiding.push(AidingSample(d));
    }
    if (gps_on) {
      // Under water: a receiver reporting no fix, its position meaningless.
      PositionFixSample f;
      f.stamp = now;
      f.position = Eigen::Vector3d(500.0, -300.0, 0.0);
      f.fix = false;
      (void)aiding.push(AidingSample(f));
    }
  }
  void stop() noexcept override { ++stops; }
  bool imu_on = true, attitude_on = true, depth_on = true, dvl_on = true, dvl_lock = true;
  bool gps_on = true;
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

// The sensors are those navigation.yaml's `sensors:` map configures, named
// as the fault matrix names them: the INS's IMU and AHRS outputs are the ins.
TEST_F(Fixture, SensorsAreTheConfiguredOnesByName) {
  EXPECT_EQ(namesOf(navigation.sensors()),
            (std::vector<std::string>{"ins", "dvl", "pressure", "gps"}));
  FilteredNavigation without_gps_and_dvl(sensors, navigationYamlWithout({"gps", "dvl"}));
  EXPECT_EQ(namesOf(without_gps_and_dvl.sensors()), (std::vector<std::string>{"ins", "pressure"}));
  FilteredNavigation ahrs_only(sensors, navigationYamlWithout({"imu", "dvl", "gps", "depth"}));
  EXPECT_EQ(namesOf(ahrs_only.sensors()), (std::vector<std::string>{"ins"}));
  // From explicit configurations: the links it lists, nothing by default.
  const auto filter = navigation::NavigationFilterConfig::fromConfig(navigationYaml()["filter"]);
  FilteredNavigationConfig config;
  EXPECT_TRUE(FilteredNavigation(sensors, filter, config).sensors().empty());
  config.links[static_cast<int>(NavigationLink::kGps)] = true;
  EXPECT_EQ(namesOf(FilteredNavigation(sensors, filter, config).sensors()),
            (std::vector<std::string>{"gps"}));
}

// Each link follows its own sensor: starting until heard, ok while heard,
// fault after its navigation.yaml timeout (dvl 0.5 s, depth 1.0 s, position
// 3.0 s, device.imu_timeout 0.1 s), ok again when heard; offline once stopped.
TEST_F(Fixture, EachSensorIsOkWhileHeardAndAFaultAfterItsTimeout) {
  const std::vector<const Device*> links = navigation.sensors();
  ASSERT_EQ(links.size(), 4u);
  const Device& ins = *links[0];
  const Device& dvl = *links[1];
  const Device& pressure = *links[2];
  const Device& gps = *links[3];
  for (const Device* link : links) {
    EXPECT_EQ(link->health().state, DeviceState::kOffline);
  }
  navigation.start(now);
  EXPECT_EQ(dvl.health().state, DeviceState::kStarting);
  EXPECT_STREQ(dvl.health().reason, "no dvl message yet");
  sensors.gps_on = false;
  tick();
  for (const Device* link : {&ins, &dvl, &pressure}) {
    EXPECT_EQ(link->health().state, DeviceState::kOk) << link->name();
    EXPECT_DOUBLE_EQ(link->health().last_feedback, now);
  }
  EXPECT_EQ(gps.health().state, DeviceState::kStarting);
  EXPECT_STREQ(gps.health().reason, "no gps message yet");
  sensors.gps_on = true;
  tick();
  EXPECT_EQ(gps.health().state, DeviceState::kOk);

  sensors.dvl_on = false;
  tick(49);
  EXPECT_EQ(dvl.health().state, DeviceState::kOk);
  tick(2);
  EXPECT_EQ(dvl.health().state, DeviceState::kFault);
  EXPECT_STREQ(dvl.health().reason, "no dvl message within its timeout");
  EXPECT_EQ(navigation.health().state, DeviceState::kOk);  // the navigation goes on
  sensors.dvl_on = true;
  tick();
  EXPECT_EQ(dvl.health().state, DeviceState::kOk);

  sensors.depth_on = false;
  tick(99);
  EXPECT_EQ(pressure.health().state, DeviceState::kOk);
  tick(2);
  EXPECT_EQ(pressure.health().state, DeviceState::kFault);
  EXPECT_STREQ(pressure.health().reason, "no pressure message within its timeout");
  sensors.depth_on = true;

  sensors.gps_on = false;
  tick(299);
  EXPECT_EQ(gps.health().state, DeviceState::kOk);
  tick(2);
  EXPECT_EQ(gps.health().state, DeviceState::kFault);
  EXPECT_STREQ(gps.health().reason, "no gps message within its timeout");
  sensors.gps_on = true;
  tick();
  EXPECT_EQ(gps.health().state, DeviceState::kOk);
  EXPECT_EQ(pressure.health().state, DeviceState::kOk);

  navigation.stop();
  for (const Device* link : links) {
    EXPECT_EQ(link->health().state, DeviceState::kOffline) << link->name();
  }
}

// The INS's attitude output alone keeps the ins heard; losing both of its
// outputs faults the ins alone, however long the aiding waits for an IMU
// sample (the other sensors stay heard).
TEST_F(Fixture, ALostInsFaultsTheInsAlone) {
  const std::vector<const Device*> links = navigation.sensors();
  navigation.start(now);
  tick(10);
  sensors.imu_on = false;
  tick(50);
  EXPECT_EQ(links[0]->health().state, DeviceState::kOk);  // its attitude output
  EXPECT_EQ(navigation.health().state, DeviceState::kFault);
  sensors.attitude_on = false;
  tick(500);
  EXPECT_EQ(links[0]->health().state, DeviceState::kFault);
  EXPECT_STREQ(links[0]->health().reason, "no ins message within its timeout");
  for (std::size_t i = 1; i < links.size(); ++i) {
    EXPECT_EQ(links[i]->health().state, DeviceState::kOk) << links[i]->name();
  }
}

// A DVL without bottom lock and a GPS without a fix still send: their links
// are ok. Neither is fused: the DVL's velocity is missing aiding, the fix is
// counted as no fix, neither accepted nor rejected.
TEST_F(Fixture, ADvlWithoutBottomLockAndAGpsWithoutAFixAreHeardNotFused) {
  const std::vector<const Device*> links = navigation.sensors();
  navigation.start(now);
  tick(10);
  sensors.dvl_lock = false;
  tick(300);
  EXPECT_EQ(links[1]->health().state, DeviceState::kOk);
  EXPECT_EQ(links[3]->health().state, DeviceState::kOk);
  EXPECT_NE(navigation.sample().missing_aiding & (1u << 2), 0u);
  EXPECT_NE(navigation.sample().missing_aiding & (1u << 4), 0u);
  const auto position = static_cast<int>(navigation::Aiding::kPosition);
  EXPECT_EQ(navigation.counters().accepted[position], 0u);
  EXPECT_EQ(navigation.counters().outliers[position], 0u);
  EXPECT_GE(navigation.counters().no_fix, 300u);
  EXPECT_GE(navigation.counters().no_bottom_lock, 300u);
  EXPECT_NEAR(navigation.sample().position.head<2>().norm(), 0.0, 0.1);  // not (500, -300)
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
