// DeviceHealthMonitor: faults latch once control runs and stay latched when
// the device reports ok again, until cleared (which needs the device ok);
// a watched-only device (the CP meter) never latches; every transition is an event, numbered, in
// a ring that keeps the last ones.

#include "mission/runtime/device_health_monitor.hpp"

#include <gtest/gtest.h>

#include "tests/mission/runtime/scripted_devices.hpp"

namespace uvms::mission {
namespace {

using drivers::DeviceState;

struct Health : ::testing::Test {
  testing::ScriptedVehicle vehicle;
  DeviceHealthMonitor monitor{{&vehicle.bravo, &vehicle.piston}, {&vehicle.cp_meter}, 16};

  void SetUp() override {
    for (auto* device : std::initializer_list<drivers::Device*>{&vehicle.bravo, &vehicle.piston,
                                                                &vehicle.cp_meter}) {
      device->start(0.0);
    }
  }
  void fault(testing::Scripted<drivers::JointDevice>& device, const char* reason) {
    device.health_.state = DeviceState::kFault;
    device.health_.reason = reason;
  }
};

TEST_F(Health, AFaultBeforeControlBeginsIsReportedButDoesNotLatch) {
  fault(vehicle.bravo, "feedback timeout");
  monitor.update(0.0);
  EXPECT_EQ(monitor.reported(monitor.find("bravo")), DeviceState::kFault);
  EXPECT_FALSE(monitor.latched(monitor.find("bravo")));
  EXPECT_EQ(monitor.firstLatched(), -1);
}

TEST_F(Health, AFaultLatchesAndStaysLatchedWhenTheDeviceRecovers) {
  monitor.arm();
  monitor.update(1.0);
  fault(vehicle.bravo, "feedback timeout");
  monitor.update(2.0);
  const int bravo = monitor.find("bravo");
  ASSERT_EQ(bravo, 0);
  EXPECT_TRUE(monitor.latched(bravo));
  EXPECT_STREQ(monitor.latchedReason(bravo), "feedback timeout");
  EXPECT_DOUBLE_EQ(monitor.latchedSince(bravo), 2.0);
  vehicle.bravo.health_.state = DeviceState::kOk;
  vehicle.bravo.health_.reason = "ok";
  monitor.update(3.0);
  EXPECT_EQ(monitor.reported(bravo), DeviceState::kOk);
  EXPECT_TRUE(monitor.latched(bravo));
  EXPECT_EQ(monitor.firstLatched(), bravo);
  EXPECT_TRUE(monitor.clear(bravo, 4.0));
  EXPECT_FALSE(monitor.latched(bravo));
  EXPECT_EQ(monitor.firstLatched(), -1);
}

TEST_F(Health, AFaultIsNotClearedWhileTheDeviceStillReportsIt) {
  monitor.arm();
  fault(vehicle.piston, "heartbeat lost");
  monitor.update(1.0);
  const int piston = monitor.find("piston");
  EXPECT_FALSE(monitor.clear(piston, 2.0));
  EXPECT_TRUE(monitor.latched(piston));
  EXPECT_TRUE(monitor.clear(monitor.find("bravo"), 2.0));  // not latched: nothing to clear
}

TEST_F(Health, AWatchedOnlyDeviceIsReportedButNeverLatches) {
  monitor.arm();
  vehicle.cp_meter.health_.state = DeviceState::kFault;
  vehicle.cp_meter.health_.last_feedback = 0.7;
  monitor.update(1.0);
  const int meter = monitor.find("cp_meter");
  EXPECT_EQ(monitor.reported(meter), DeviceState::kFault);
  EXPECT_FALSE(monitor.latched(meter));
  EXPECT_FALSE(monitor.latches(meter));
  EXPECT_TRUE(monitor.latches(monitor.find("bravo")));
  EXPECT_EQ(monitor.firstLatched(), -1);
  const HealthEvent* reported = monitor.event(monitor.eventCount() - 1);
  ASSERT_NE(reported, nullptr);
  EXPECT_EQ(reported->device, meter);
  EXPECT_EQ(reported->state, DeviceState::kFault);
  EXPECT_EQ(reported->change, HealthChange::kReported);
  EXPECT_DOUBLE_EQ(reported->last_feedback, 0.7);  // when it went silent
}

TEST_F(Health, EveryTransitionIsANumberedEvent) {
  monitor.update(0.0);  // first sight of each device: three "reported ok"
  monitor.arm();
  fault(vehicle.bravo, "feedback timeout");
  monitor.update(1.0);  // reported fault, latched
  vehicle.bravo.health_.state = DeviceState::kOk;
  monitor.update(2.0);                 // reported ok (still latched)
  ASSERT_TRUE(monitor.clear(0, 3.0));  // cleared
  ASSERT_EQ(monitor.eventCount(), 7);
  const HealthEvent* latched = monitor.event(4);
  ASSERT_NE(latched, nullptr);
  EXPECT_EQ(latched->change, HealthChange::kLatched);
  EXPECT_EQ(latched->device, 0);
  EXPECT_DOUBLE_EQ(latched->time, 1.0);
  EXPECT_STREQ(latched->reason, "feedback timeout");
  EXPECT_TRUE(latched->latched);
  const HealthEvent* recovered = monitor.event(5);
  ASSERT_NE(recovered, nullptr);
  EXPECT_EQ(recovered->change, HealthChange::kReported);
  EXPECT_EQ(recovered->state, DeviceState::kOk);
  EXPECT_TRUE(recovered->latched);
  const HealthEvent* cleared = monitor.event(6);
  ASSERT_NE(cleared, nullptr);
  EXPECT_EQ(cleared->change, HealthChange::kCleared);
  EXPECT_FALSE(cleared->latched);
  EXPECT_EQ(monitor.event(7), nullptr);
  EXPECT_EQ(monitor.event(-1), nullptr);
}

TEST_F(Health, TheRingKeepsTheLastEvents) {
  DeviceHealthMonitor small({&vehicle.bravo}, {}, 2);
  for (int i = 0; i < 5; ++i) {
    vehicle.bravo.health_.state = i % 2 == 0 ? DeviceState::kOk : DeviceState::kStarting;
    small.update(i);
  }
  ASSERT_EQ(small.eventCount(), 5);
  EXPECT_EQ(small.event(2), nullptr);
  ASSERT_NE(small.event(3), nullptr);
  EXPECT_DOUBLE_EQ(small.event(3)->time, 3.0);
  EXPECT_DOUBLE_EQ(small.event(4)->time, 4.0);
}

TEST(HealthConstruction, RefusesANullDeviceAndNoRoomForEvents) {
  testing::ScriptedVehicle vehicle;
  EXPECT_THROW(DeviceHealthMonitor({nullptr}, {}, 4), std::invalid_argument);
  EXPECT_THROW(DeviceHealthMonitor({&vehicle.bravo}, {nullptr}, 4), std::invalid_argument);
  EXPECT_THROW(DeviceHealthMonitor({&vehicle.bravo}, {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace uvms::mission
