#include "drivers/nav/navigation_sensor_health.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

TEST(NavigationSensorHealth, NamesAreTheFaultMatrixOnes) {
  EXPECT_STREQ(navigationLinkName(NavigationLink::kIns), "ins");
  EXPECT_STREQ(navigationLinkName(NavigationLink::kDvl), "dvl");
  EXPECT_STREQ(navigationLinkName(NavigationLink::kPressure), "pressure");
  EXPECT_STREQ(navigationLinkName(NavigationLink::kGps), "gps");
  EXPECT_STREQ(NavigationSensorHealth(NavigationLink::kPressure, 1.0).name(), "pressure");
}

// Offline until begun; starting until heard; ok while heard within the
// timeout; fault once silent beyond it; ok again when heard; offline after
// the end.
TEST(NavigationSensorHealth, StartingOkFaultAndOkAgain) {
  NavigationSensorHealth dvl(NavigationLink::kDvl, 0.5);
  EXPECT_EQ(dvl.health().state, DeviceState::kOffline);
  dvl.begin();
  dvl.check(10.0);
  EXPECT_EQ(dvl.health().state, DeviceState::kStarting);
  EXPECT_STREQ(dvl.health().reason, "no dvl message yet");
  EXPECT_LT(dvl.health().last_feedback, 0.0);
  dvl.check(100.0);  // never heard: starting however long, not a fault
  EXPECT_EQ(dvl.health().state, DeviceState::kStarting);

  dvl.heard(100.1);
  dvl.check(100.1);
  EXPECT_EQ(dvl.health().state, DeviceState::kOk);
  EXPECT_DOUBLE_EQ(dvl.health().last_feedback, 100.1);
  dvl.check(100.6);  // 0.5 s after: still within the timeout
  EXPECT_EQ(dvl.health().state, DeviceState::kOk);
  dvl.check(100.61);
  EXPECT_EQ(dvl.health().state, DeviceState::kFault);
  EXPECT_STREQ(dvl.health().reason, "no dvl message within its timeout");
  EXPECT_DOUBLE_EQ(dvl.health().last_feedback, 100.1);

  dvl.heard(103.0);
  dvl.check(103.0);
  EXPECT_EQ(dvl.health().state, DeviceState::kOk);
  EXPECT_STREQ(dvl.health().reason, "ok");

  dvl.end();
  EXPECT_EQ(dvl.health().state, DeviceState::kOffline);
  EXPECT_STREQ(dvl.health().reason, "stopped");
  dvl.heard(104.0);  // not watched any more
  dvl.check(104.0);
  EXPECT_EQ(dvl.health().state, DeviceState::kOffline);

  dvl.begin();  // a restart waits for the sensor again
  dvl.check(105.0);
  EXPECT_EQ(dvl.health().state, DeviceState::kStarting);
}

// The Device calls do nothing: the navigation drives the link.
TEST(NavigationSensorHealth, ItsDeviceCallsDoNothing) {
  NavigationSensorHealth gps(NavigationLink::kGps, 3.0);
  gps.start(0.0);
  gps.update(1.0);
  EXPECT_EQ(gps.health().state, DeviceState::kOffline);
  gps.begin();
  gps.heard(1.0);
  gps.check(1.0);
  gps.stop();
  gps.update(10.0);
  EXPECT_EQ(gps.health().state, DeviceState::kOk);
  EXPECT_STREQ(gps.health().reason, "ok");
}

TEST(NavigationSensorHealth, EachLinkNamesItselfInItsReasons) {
  for (int i = 0; i < kNavigationLinkCount; ++i) {
    const auto link = static_cast<NavigationLink>(i);
    NavigationSensorHealth health(link, 1.0);
    health.begin();
    const std::string name = navigationLinkName(link);
    EXPECT_EQ(std::string(health.health().reason), "no " + name + " message yet");
    health.heard(0.0);
    health.check(2.0);
    EXPECT_EQ(std::string(health.health().reason), "no " + name + " message within its timeout");
  }
}

// The ins is the INS's IMU or AHRS output; each other link its own sensor.
TEST(NavigationSensorHealth, FittedLinksFollowTheConfiguredSensors) {
  NavSensorsConfig sensors;
  EXPECT_EQ(fittedLinks(sensors), (std::array<bool, kNavigationLinkCount>{}));
  sensors.ahrs = NmeaDriverConfig{};
  sensors.gps = NmeaDriverConfig{};
  EXPECT_EQ(fittedLinks(sensors),
            (std::array<bool, kNavigationLinkCount>{true, false, false, true}));
  sensors.ahrs.reset();
  sensors.imu = ImuDriverConfig{};
  sensors.dvl = DvlDriverConfig{};
  sensors.depth = NmeaDriverConfig{};
  sensors.gps.reset();
  EXPECT_EQ(fittedLinks(sensors),
            (std::array<bool, kNavigationLinkCount>{true, true, true, false}));
}

}  // namespace
}  // namespace uvms::drivers
