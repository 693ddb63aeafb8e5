#include "drivers/nav/vnymr_imu_driver.hpp"

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

// VN-100 User Manual UM001 rev. 2.22, section 7.2.3 (its example response,
// a unit nearly level and at rest) and a $VNYMR line of a VN-100 captured in
// robotika/osgar (osgar/drivers/test_imu.py).
const std::string kManual =
    "$VNRRG,27,+006.380,+000.023,-001.953,+1.0640,-0.2531,+3.0614,+00.005,+00.344,-09.758,"
    "-0.001222,-0.000450,-0.001218*4F\r\n";
const std::string kCaptured =
    "$VNYMR,-095.878,+008.933,-009.419,+00.1785,+00.1474,+00.5479,+00.252,-03.706,-03.874,"
    "-01.012502,-00.234810,+00.247165*66\r\n";

struct Fixture {
  explicit Fixture(bool attitude) {
    config.link.format = NavFormat::kVnymr;
    config.link.latency = 0.008;
    config.attitude = attitude;
  }
  ImuDriverConfig config;
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport{pipe};
  ManualClock clock{20.0};
  ImuQueue imu;
  AidingQueue aiding;
  // Sends `line` to a fresh driver and polls it once.
  const VnymrImuDriver& poll(const std::string& line) {
    driver.emplace(transport, clock, config);
    pipe.push(bytes(line));
    driver->poll(imu, aiding);
    return *driver;
  }
  std::optional<VnymrImuDriver> driver;
};

TEST(VnymrImuDriver, GivesSpecificForceAndRateAsTheUnitReportsThem) {
  Fixture f(true);
  const VnymrImuDriver& driver = f.poll(kCaptured);
  ASSERT_EQ(f.imu.size(), 1u);
  EXPECT_DOUBLE_EQ(f.imu[0].stamp, 20.0 - 0.008);
  EXPECT_TRUE(f.imu[0].specific_force.isApprox(Eigen::Vector3d(0.252, -3.706, -3.874)));
  EXPECT_TRUE(f.imu[0].angular_velocity.isApprox(Eigen::Vector3d(-1.012502, -0.234810, 0.247165)));
  ASSERT_EQ(f.aiding.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<navigation::AttitudeSample>(f.aiding[0]).stamp, 20.0 - 0.008);
  EXPECT_EQ(driver.stats().samples, 1u);
}

TEST(VnymrImuDriver, AttitudeAndSpecificForceAgreeOnGravityAtRest) {
  // The manual's unit at rest: its yaw, pitch and roll, composed as the
  // 3-2-1 Euler angles of the sensor in NED, rotate its specific force onto
  // (0, 0, -g). A roll of the other sign would leave 0.67 m/s^2 level.
  Fixture f(true);
  f.poll(kManual);
  ASSERT_EQ(f.imu.size(), 1u);
  ASSERT_EQ(f.aiding.size(), 1u);
  const Eigen::Quaterniond q = std::get<navigation::AttitudeSample>(f.aiding[0]).orientation;
  const Eigen::Vector3d down = q * f.imu[0].specific_force;
  EXPECT_LT(down.head<2>().norm(), 0.02);
  EXPECT_NEAR(down.z(), -9.76, 0.01);
  // Heading 6.38 deg: the sensor's x points just east of north.
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x.y(), x.x()), 6.380 * M_PI / 180.0, 1e-9);
}

TEST(VnymrImuDriver, CountsRejectsAndLeavesAttitudeOutWhenConfigured) {
  Fixture f(false);
  std::string corrupt = kCaptured;
  corrupt[10] = '7';  // checksum no longer matches
  const VnymrImuDriver& driver = f.poll(corrupt +
                                        "$VNYMR,+1,+2*5D\r\n"  // two fields
                                        "$VNERR,03*72\r\n"     // an error reply
                                        "garbage" +
                                        kCaptured);
  EXPECT_EQ(f.imu.size(), 1u);
  EXPECT_EQ(f.aiding.size(), 0u);
  EXPECT_EQ(driver.framer().rejects()[static_cast<int>(NmeaReject::kBadChecksum)], 1u);
  EXPECT_EQ(driver.framer().rejects()[static_cast<int>(NmeaReject::kGarbage)], 1u);
  EXPECT_EQ(driver.stats().malformed, 1u);
  EXPECT_EQ(driver.stats().ignored, 1u);
}

TEST(VnymrImuDriver, ConsumeStampsWithTheGivenTimeAndPollAllocatesNothing) {
  Fixture f(true);
  VnymrImuDriver driver(f.transport, f.clock, f.config);
  const std::vector<std::uint8_t> line = bytes(kCaptured);
  driver.consume(line.data(), line.size(), 7.5, f.imu, f.aiding);
  ASSERT_EQ(f.imu.size(), 1u);
  EXPECT_DOUBLE_EQ(f.imu[0].stamp, 7.5 - 0.008);
  f.imu.clear();
  f.aiding.clear();
  for (int i = 0; i < 5; ++i)
    f.pipe.push(line);
  const ::uvms::testing::AllocationCounter counter;
  driver.poll(f.imu, f.aiding);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(f.imu.size(), 5u);
}

}  // namespace
}  // namespace uvms::drivers
