// NavSensorEmulator: a sample's bytes leave at its measurement time plus the
// sensor's latency, so that our driver, stamping receive time minus that
// latency, gets the measurement time back; faults and full queues.

#include "drivers/sim/emulators/nav_sensor_emulator.hpp"

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "drivers/nav/nav_sensor_suite.hpp"
#include "libuvms/common/clock.hpp"
#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers::emulators {
namespace {

constexpr double kLatency = 0.02;

NavSensorsConfig depthSensor() {
  NavSensorsConfig c;
  NmeaDriverConfig depth;
  depth.link.latency = kLatency;
  c.depth = depth;
  return c;
}

struct Fixture {
  Fixture() {
    auto memory = std::make_unique<drivers::testing::MemoryTransport>(pipe);
    sensor = std::make_unique<NavSensorEmulator>(NavStream::kDepth, kLatency, std::move(memory));
  }
  EncodedNavSample depth(double value) {
    EncodedNavSample e;
    EXPECT_TRUE(encoder.encodeAiding(
        0.0, navigation::AidingSample{navigation::DepthSample{0.0, value}}, e));
    return e;
  }
  // What our depth driver makes of everything written so far, received at `now`.
  AidingQueue decode(double now) {
    AidingQueue aiding;
    ImuQueue imu;
    suite.consume(NavStream::kDepth, pipe.outbound.data(), pipe.outbound.size(), now, imu, aiding);
    pipe.outbound.clear();
    return aiding;
  }
  drivers::testing::MemoryPipe pipe;
  std::unique_ptr<NavSensorEmulator> sensor;
  NavSampleEncoder encoder{depthSensor()};
  ManualClock clock;
  NavSensorSuite suite{depthSensor(), clock};
};

TEST(NavSensorEmulator, BytesLeaveAtTheMeasurementPlusTheLatencyAndDecodeToTheMeasurementTime) {
  Fixture f;
  EXPECT_STREQ(f.sensor->name(), "depth");
  EXPECT_FALSE(f.sensor->reportsFaults());
  f.sensor->queue(f.depth(12.5), 1.0);
  f.sensor->update(1.0);
  f.sensor->update(1.0 + kLatency - 1e-3);
  EXPECT_TRUE(f.pipe.outbound.empty());
  f.sensor->update(1.0 + kLatency);
  const AidingQueue aiding = f.decode(1.0 + kLatency);
  ASSERT_EQ(aiding.size(), 1U);
  const auto& depth = std::get<navigation::DepthSample>(aiding[0]);
  EXPECT_NEAR(depth.stamp, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(depth.depth, 12.5);
  EXPECT_EQ(f.sensor->streamStats().samples, 1U);
  EXPECT_EQ(f.sensor->streamStats().bytes, f.depth(12.5).size);
}

TEST(NavSensorEmulator, ALateUpdateSendsEverythingDueInOrder) {
  Fixture f;
  f.sensor->queue(f.depth(1.0), 1.0);
  f.sensor->queue(f.depth(2.0), 1.2);
  f.sensor->queue(f.depth(3.0), 1.4);
  f.sensor->update(1.25);  // a stalled tick: the two first are due
  const AidingQueue aiding = f.decode(1.25);
  ASSERT_EQ(aiding.size(), 2U);
  EXPECT_DOUBLE_EQ(std::get<navigation::DepthSample>(aiding[0]).depth, 1.0);
  EXPECT_DOUBLE_EQ(std::get<navigation::DepthSample>(aiding[1]).depth, 2.0);
}

TEST(NavSensorEmulator, SilentStopsTheBytesCorruptIsRejectedLateAddsTheDelay) {
  Fixture f;
  f.sensor->faults().silent = true;
  f.sensor->queue(f.depth(1.0), 1.0);
  f.sensor->update(1.1);
  EXPECT_TRUE(f.pipe.outbound.empty());
  EXPECT_EQ(f.sensor->stats().suppressed, 1U);

  f.sensor->faults() = DeviceFaults{};
  f.sensor->faults().corrupt = true;
  f.sensor->queue(f.depth(2.0), 2.0);
  f.sensor->update(2.1);
  EXPECT_EQ(f.decode(2.1).size(), 0U);  // our driver rejects it
  const NavCounters counters = f.suite.counters(NavStream::kDepth);
  bool rejected = false;
  for (std::size_t i = 0; i < counters.size; ++i) {
    rejected |=
        std::string(counters.items[i].name) == "bad_checksum" && counters.items[i].value == 1;
  }
  EXPECT_TRUE(rejected);

  f.sensor->faults() = DeviceFaults{};
  f.sensor->faults().delay = 0.3;
  f.sensor->queue(f.depth(3.0), 3.0);
  f.sensor->update(3.0 + kLatency);
  f.sensor->update(3.0 + kLatency + 0.29);
  EXPECT_TRUE(f.pipe.outbound.empty());
  f.sensor->update(3.0 + kLatency + 0.3);
  EXPECT_EQ(f.decode(3.32).size(), 1U);
}

TEST(NavSensorEmulator, WhatTheWireOrTheQueueCannotTakeIsCountedDropped) {
  Fixture f;
  const std::size_t size = f.depth(1.0).size;
  for (std::size_t i = 0; i < NavSensorEmulator::kInFlight + 2; ++i) {
    f.sensor->queue(f.depth(1.0), 1.0);
  }
  EXPECT_EQ(f.sensor->streamStats().dropped, 2U);
  f.pipe.refuse_writes = true;  // a pty whose buffers are full
  f.sensor->update(2.0);
  EXPECT_EQ(f.sensor->streamStats().dropped, NavSensorEmulator::kInFlight + 2);
  EXPECT_EQ(f.sensor->streamStats().dropped_bytes, (NavSensorEmulator::kInFlight + 2) * size);
  EXPECT_EQ(f.sensor->streamStats().samples, 0U);
}

TEST(NavSensorEmulator, QueueAndUpdateAllocateNothing) {
  Fixture f;
  const EncodedNavSample sample = f.depth(1.0);
  f.pipe.outbound.reserve(1 << 20);
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 200; ++i) {
    f.sensor->queue(sample, 0.01 * i);
    f.sensor->update(0.01 * i);
  }
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace uvms::drivers::emulators
