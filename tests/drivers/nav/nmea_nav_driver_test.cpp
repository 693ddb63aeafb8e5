#include "drivers/nav/nmea_nav_driver.hpp"

#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

std::string line(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof(tail), "*%02X\r\n", nmeaChecksum(body));
  return "$" + body + tail;
}

struct Fixture {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport{pipe};
  ManualClock clock{50.0};
  AidingQueue queue;
};

TEST(NmeaNavDriver, AttitudeIsHeadingThenPitchThenRoll) {
  Fixture f;
  NmeaDriverConfig c;
  c.link.latency = 0.01;
  NmeaNavDriver driver(f.transport, f.clock, c);
  f.pipe.push(bytes(line("PASHR,093015.250,90.00,T,+10.00,+0.00,+0.00,0.01,0.01,0.05,1,1")));
  f.pipe.push(bytes(line("HEHDT,270.00,T")));
  driver.poll(f.queue);
  ASSERT_EQ(f.queue.size(), 2u);
  const auto& a = std::get<navigation::AttitudeSample>(f.queue[0]);
  EXPECT_DOUBLE_EQ(a.stamp, 49.99);
  // Heading 90 deg: the sensor's x points east; rolled 10 deg starboard
  // down, its y axis dips: y in NED = (-cos 10, 0, sin 10).
  const Eigen::Vector3d x = a.orientation * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = a.orientation * Eigen::Vector3d::UnitY();
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  const double r = 10.0 * M_PI / 180.0;
  EXPECT_TRUE(y.isApprox(Eigen::Vector3d(-std::cos(r), 0, std::sin(r)), 1e-12));
  const auto& h = std::get<navigation::HeadingSample>(f.queue[1]);
  EXPECT_NEAR(h.heading, -M_PI / 2, 1e-12);
}

TEST(NmeaNavDriver, GgaBecomesALocalHorizontalFix) {
  Fixture f;
  NmeaDriverConfig c;
  c.origin_latitude = 48.0 + 7.0 / 60.0;
  c.origin_longitude = 11.0 + 31.0 / 60.0;
  c.fix_stddev = 0.5;
  NmeaNavDriver driver(f.transport, f.clock, c);
  f.pipe.push(bytes("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"));
  f.pipe.push(bytes(line("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W")));
  driver.poll(f.queue);
  ASSERT_EQ(f.queue.size(), 1u);
  const auto& fix = std::get<navigation::PositionFixSample>(f.queue[0]);
  EXPECT_TRUE(fix.fix);
  // 0.038 arc minutes north: about 70 m (1852 m per minute of latitude).
  EXPECT_NEAR(fix.position.x(), 0.038 * 1852.0, 0.5);
  EXPECT_NEAR(fix.position.y(), 0.0, 1e-6);
  EXPECT_FALSE(fix.has_down);
  EXPECT_DOUBLE_EQ(fix.stddev.x(), 0.45);  // 0.5 m x HDOP 0.9
  EXPECT_EQ(driver.stats().no_fix, 0u);
  EXPECT_EQ(driver.stats().ignored, 1u);
}

// A receiver without a fix keeps sending GGA, quality 0 and the position
// fields empty (or stale): each becomes a sample without a fix, stamped like
// any other, so that the link is seen alive. A malformed one does not.
TEST(NmeaNavDriver, AGgaWithoutAFixBecomesASampleWithoutAFix) {
  Fixture f;
  NmeaDriverConfig c;
  c.link.latency = 0.1;
  NmeaNavDriver driver(f.transport, f.clock, c);
  f.pipe.push(bytes(line("GPGGA,123520,,,,,0,00,,,M,,M,,")));
  f.pipe.push(bytes(line("GPGGA,,,,,,0,00,99.99,,,,,,")));
  f.pipe.push(bytes(line("GPGGA,123521,4807.038,N,01131.000,E,0,00,,,M,,M,,")));
  f.pipe.push(bytes(line("GPGGA,123522,,,,,x,00,,,M,,M,,")));
  driver.poll(f.queue);
  ASSERT_EQ(f.queue.size(), 3u);
  for (std::size_t i = 0; i < f.queue.size(); ++i) {
    const auto& none = std::get<navigation::PositionFixSample>(f.queue[i]);
    EXPECT_FALSE(none.fix);
    EXPECT_DOUBLE_EQ(none.stamp, 49.9);
  }
  EXPECT_EQ(driver.stats().no_fix, 3u);
  EXPECT_EQ(driver.stats().samples, 3u);
  EXPECT_EQ(driver.stats().malformed, 1u);
}

TEST(NmeaNavDriver, DepthFromDptAndFromPressure) {
  Fixture f;
  NmeaDriverConfig c;
  c.water_density = 1025.0;
  c.atmospheric_pressure = 101325.0;
  NmeaNavDriver driver(f.transport, f.clock, c);
  f.pipe.push(bytes(line("SDDPT,12.50,0.00")));
  f.pipe.push(bytes(line("YXXDR,P,2.018150,B,PRESS")));
  f.pipe.push(bytes(line("YXXDR,P,abc,B,PRESS")));
  driver.poll(f.queue);
  ASSERT_EQ(f.queue.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<navigation::DepthSample>(f.queue[0]).depth, 12.5);
  // (201815 - 101325) Pa / (1025 kg/m^3 * 9.81 m/s^2) = 9.9937 m
  EXPECT_NEAR(std::get<navigation::DepthSample>(f.queue[1]).depth, 9.9937, 1e-4);
  EXPECT_EQ(driver.stats().malformed, 1u);
}

TEST(NmeaNavDriver, PollAllocatesNothing) {
  Fixture f;
  NmeaNavDriver driver(f.transport, f.clock, NmeaDriverConfig{});
  for (int i = 0; i < 10; ++i)
    f.pipe.push(bytes(line("HEHDT,10.00,T")));
  const ::uvms::testing::AllocationCounter counter;
  driver.poll(f.queue);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(f.queue.size(), 10u);
}

}  // namespace
}  // namespace uvms::drivers
