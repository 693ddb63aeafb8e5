#include "drivers/nav/nav_sensor_suite.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/serial/transport_error.hpp"
#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

// A captured VN-100 line (robotika/osgar, osgar/drivers/test_imu.py), the
// reference GGA of NMEA 0183 and two sentences checksummed by hand.
const std::string kVnymr =
    "$VNYMR,-095.878,+008.933,-009.419,+00.1785,+00.1474,+00.5479,+00.252,-03.706,-03.874,"
    "-01.012502,-00.234810,+00.247165*66\r\n";
const std::string kHdt = "$HEHDT,270.00,T*1A\r\n";
const std::string kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";
const std::string kDpt = "$SDDPT,12.500,0.000*61\r\n";

NavSensorConfig link(const std::string& device, NavFormat format, double latency) {
  NavSensorConfig l;
  l.transport.device = device;
  l.format = format;
  l.latency = latency;
  return l;
}

NavSensorsConfig allSensors() {
  NavSensorsConfig c;
  c.imu = ImuDriverConfig{link("imu", NavFormat::kVnymr, 0.008), true};
  c.dvl = DvlDriverConfig{link("dvl", NavFormat::kPd0, 0.05), 25.0};
  NmeaDriverConfig nmea;
  nmea.link = link("ahrs", NavFormat::kNmea, 0.005);
  c.ahrs = nmea;
  nmea.link = link("gps", NavFormat::kNmea, 0.1);
  nmea.origin_latitude = 48.0 + 7.0 / 60.0;
  nmea.origin_longitude = 11.0 + 31.0 / 60.0;
  c.gps = nmea;
  nmea.link = link("depth", NavFormat::kNmea, 0.02);
  c.depth = nmea;
  return c;
}

// Memory pipes by device name; the opener hands out their transports.
struct Wires {
  std::map<std::string, testing::MemoryPipe> pipes;
  std::vector<std::string> opened;
  std::string refuse;  // a device whose opening fails
  NavSensorSuite::TransportOpener opener() {
    return [this](const ByteTransportConfig& c) -> std::unique_ptr<ByteTransport> {
      if (c.device == refuse)
        throw TransportError("cannot open " + c.device, 2);
      opened.push_back(c.device);
      return std::make_unique<testing::MemoryTransport>(pipes[c.device]);
    };
  }
  void fill() {
    pipes["imu"].push(bytes(kVnymr));
    pipes["dvl"].push(testing::encoded(testing::testEnsemble()));
    pipes["ahrs"].push(bytes(kHdt));
    pipes["gps"].push(bytes(kGga));
    pipes["depth"].push(bytes(kDpt));
  }
};

template <typename T>
const T* find(const AidingQueue& q) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (const T* s = std::get_if<T>(&q[i]))
      return s;
  }
  return nullptr;
}

std::uint64_t counter(const NavCounters& c, const std::string& name) {
  for (std::size_t i = 0; i < c.size; ++i) {
    if (name == c.items[i].name)
      return c.items[i].value;
  }
  ADD_FAILURE() << "no counter " << name;
  return 0;
}

TEST(NavSensorSuite, PollsEverySensorAndStampsWithItsLatency) {
  Wires wires;
  ManualClock clock(100.0);
  NavSensorSuite suite(allSensors(), clock, wires.opener());
  suite.start(clock.now());
  EXPECT_EQ(wires.opened.size(), 5u);
  wires.fill();
  ImuQueue imu;
  AidingQueue aiding;
  suite.poll(clock.now(), imu, aiding);
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_DOUBLE_EQ(imu[0].stamp, 100.0 - 0.008);
  EXPECT_TRUE(imu[0].specific_force.isApprox(Eigen::Vector3d(0.252, -3.706, -3.874)));
  ASSERT_EQ(aiding.size(), 5u);  // the IMU's attitude, DVL, heading, fix, depth
  EXPECT_DOUBLE_EQ(find<navigation::AttitudeSample>(aiding)->stamp, 100.0 - 0.008);
  EXPECT_DOUBLE_EQ(find<navigation::DvlSample>(aiding)->stamp, 100.0 - 0.05);
  EXPECT_DOUBLE_EQ(find<navigation::HeadingSample>(aiding)->stamp, 100.0 - 0.005);
  EXPECT_NEAR(find<navigation::HeadingSample>(aiding)->heading, -M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(find<navigation::PositionFixSample>(aiding)->stamp, 100.0 - 0.1);
  EXPECT_DOUBLE_EQ(find<navigation::DepthSample>(aiding)->stamp, 100.0 - 0.02);
  EXPECT_DOUBLE_EQ(find<navigation::DepthSample>(aiding)->depth, 12.5);
  EXPECT_EQ(counter(suite.counters(NavStream::kDvl), "samples"), 1u);
  EXPECT_EQ(counter(suite.counters(NavStream::kDvl), "ensembles"), 1u);
  EXPECT_EQ(counter(suite.counters(NavStream::kGps), "samples"), 1u);
}

TEST(NavSensorSuite, PollAllocatesNothing) {
  Wires wires;
  ManualClock clock(0.0);
  NavSensorSuite suite(allSensors(), clock, wires.opener());
  suite.start(clock.now());
  ImuQueue imu;
  AidingQueue aiding;
  for (int tick = 0; tick < 3; ++tick) {
    wires.fill();
    clock.advance(0.01);
    const ::uvms::testing::AllocationCounter allocations;
    suite.poll(clock.now(), imu, aiding);
    EXPECT_EQ(allocations.count(), 0u);
    EXPECT_EQ(imu.size(), 1u);
    EXPECT_EQ(aiding.size(), 5u);
    imu.clear();
    aiding.clear();
  }
}

TEST(NavSensorSuite, ConsumeRoutesRecordedBytesAndCountsTheUnconfigured) {
  NavSensorsConfig config = allSensors();
  config.gps.reset();
  ManualClock clock(0.0);
  NavSensorSuite suite(config, clock);  // never started: replay needs no link
  ImuQueue imu;
  AidingQueue aiding;
  const auto feed = [&](NavStream stream, const std::vector<std::uint8_t>& b, double t) {
    suite.consume(stream, b.data(), b.size(), t, imu, aiding);
  };
  feed(NavStream::kImu, bytes(kVnymr), 12.0);
  feed(NavStream::kDvl, testing::encoded(testing::testEnsemble()), 12.5);
  feed(NavStream::kGps, bytes(kGga), 13.0);
  feed(NavStream::kDepth, bytes(kDpt), 14.0);
  // A sentence split across two records completes in the second.
  const std::vector<std::uint8_t> hdt = bytes(kHdt);
  suite.consume(NavStream::kAhrs, hdt.data(), 5, 15.0, imu, aiding);
  suite.consume(NavStream::kAhrs, hdt.data() + 5, hdt.size() - 5, 15.1, imu, aiding);
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_DOUBLE_EQ(imu[0].stamp, 12.0 - 0.008);
  EXPECT_DOUBLE_EQ(find<navigation::DvlSample>(aiding)->stamp, 12.5 - 0.05);
  EXPECT_EQ(find<navigation::PositionFixSample>(aiding), nullptr);
  EXPECT_DOUBLE_EQ(find<navigation::DepthSample>(aiding)->stamp, 14.0 - 0.02);
  EXPECT_DOUBLE_EQ(find<navigation::HeadingSample>(aiding)->stamp, 15.1 - 0.005);
  EXPECT_FALSE(suite.configured(NavStream::kGps));
  EXPECT_EQ(suite.gps(), nullptr);
  const NavCounters gps = suite.counters(NavStream::kGps);
  ASSERT_EQ(gps.size, 1u);
  EXPECT_EQ(counter(gps, "unrouted"), 1u);
  EXPECT_EQ(counter(suite.counters(NavStream::kImu), "samples"), 1u);
  EXPECT_EQ(counter(suite.counters(NavStream::kAhrs), "sentences"), 1u);
}

TEST(NavSensorSuite, AFailedStartLeavesNoLinkOpenAndStopClosesThem) {
  Wires wires;
  wires.refuse = "gps";
  ManualClock clock(0.0);
  NavSensorSuite suite(allSensors(), clock, wires.opener());
  EXPECT_THROW(suite.start(0.0), TransportError);
  wires.fill();
  ImuQueue imu;
  AidingQueue aiding;
  suite.poll(0.0, imu, aiding);
  EXPECT_EQ(imu.size() + aiding.size(), 0u);

  wires.refuse.clear();
  suite.start(0.0);
  suite.poll(0.0, imu, aiding);
  EXPECT_EQ(imu.size(), 1u);
  suite.stop();
  wires.fill();
  suite.poll(0.0, imu, aiding);
  EXPECT_EQ(imu.size(), 1u);
}

}  // namespace
}  // namespace uvms::drivers
