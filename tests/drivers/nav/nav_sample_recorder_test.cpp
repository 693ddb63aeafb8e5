#include "drivers/nav/nav_sample_recorder.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/nav/nav_sensor_suite.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/pd0.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

namespace fs = std::filesystem;
using navigation::AidingSample;

NavSensorsConfig sensors() {
  NavSensorsConfig c;
  ImuDriverConfig imu;
  imu.link.format = NavFormat::kVnymr;
  imu.link.latency = 0.008;
  imu.attitude = true;
  c.imu = imu;
  DvlDriverConfig dvl;
  dvl.link.format = NavFormat::kPd0;
  dvl.link.latency = 0.05;
  c.dvl = dvl;
  NmeaDriverConfig nmea;
  nmea.link.latency = 0.005;
  c.ahrs = nmea;
  nmea.link.latency = 0.1;
  nmea.origin_latitude = 41.98;
  nmea.origin_longitude = 2.82;
  nmea.fix_stddev = 0.25;
  c.gps = nmea;
  nmea.link.latency = 0.02;
  c.depth = nmea;
  return c;
}

Eigen::Quaterniond attitude(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

class NavSampleRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        (fs::path(::testing::TempDir()) /
         ("nav_sample_recorder_" +
          std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".txt"))
            .string();
  }
  void TearDown() override { fs::remove(path_); }

  std::vector<NavRecord> records() const {
    NavRecordingReader reader(path_);
    std::vector<NavRecord> out;
    NavRecord r;
    while (reader.next(r))
      out.push_back(r);
    return out;
  }

  std::string path_;
};

TEST_F(NavSampleRecorderTest, SamplesComeBackThroughTheDriversWithinTheWiresResolution) {
  const NavSensorsConfig config = sensors();
  navigation::ImuSample imu;
  imu.angular_velocity = {0.0123456, -0.2, 1.5};
  imu.specific_force = {0.3, -0.25, -9.79};
  const Eigen::Quaterniond q = attitude(0.05, -0.1, 2.5);
  navigation::DvlSample dvl;
  dvl.velocity = {0.5123, -0.2, 0.0104};
  dvl.bottom_lock = true;
  dvl.altitude = 7.25;
  navigation::DvlSample lost;
  navigation::PositionFixSample fix;
  fix.position = {123.456, -654.321, 0.0};
  fix.stddev = Eigen::Vector3d::Constant(0.5);
  {
    NavSampleRecorder recorder(path_, config);
    EXPECT_TRUE(recorder.recordImu(10.0, imu, {9.992, q}));
    EXPECT_TRUE(recorder.recordAiding(10.001, AidingSample{navigation::AttitudeSample{0.0, q}}));
    EXPECT_TRUE(recorder.recordAiding(10.002, AidingSample{navigation::HeadingSample{0.0, -2.0}}));
    EXPECT_TRUE(recorder.recordAiding(10.003, AidingSample{navigation::DepthSample{0.0, 12.3456}}));
    EXPECT_TRUE(recorder.recordAiding(10.004, AidingSample{dvl}));
    EXPECT_TRUE(recorder.recordAiding(10.005, AidingSample{lost}));
    EXPECT_TRUE(recorder.recordAiding(10.006, AidingSample{fix}));
    EXPECT_TRUE(recorder.flush());
    EXPECT_EQ(recorder.records(), 7u);
    EXPECT_EQ(recorder.failures(), 0u);
  }
  const std::vector<NavRecord> rs = records();
  ASSERT_EQ(rs.size(), 7u);
  const std::vector<NavStream> streams{NavStream::kImu,   NavStream::kAhrs, NavStream::kAhrs,
                                       NavStream::kDepth, NavStream::kDvl,  NavStream::kDvl,
                                       NavStream::kGps};
  ManualClock clock;
  NavSensorSuite suite(config, clock);
  ImuQueue imus;
  AidingQueue aiding;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    EXPECT_EQ(rs[i].stream, streams[i]) << i;
    suite.consume(rs[i].stream, rs[i].bytes.data(), rs[i].bytes.size(), rs[i].receive_time, imus,
                  aiding);
  }
  ASSERT_EQ(imus.size(), 1u);
  EXPECT_DOUBLE_EQ(imus[0].stamp, 10.0 - 0.008);
  EXPECT_TRUE(imus[0].angular_velocity.isApprox(imu.angular_velocity, 1e-6));
  EXPECT_LT((imus[0].angular_velocity - imu.angular_velocity).cwiseAbs().maxCoeff(), 5e-7);
  EXPECT_LT((imus[0].specific_force - imu.specific_force).cwiseAbs().maxCoeff(), 5e-4);
  ASSERT_EQ(aiding.size(), 7u);  // the IMU's attitude, then the six aiding samples
  const double deg = M_PI / 180.0;
  const auto& vn = std::get<navigation::AttitudeSample>(aiding[0]);
  EXPECT_LT(angle(vn.orientation, q), 1e-3 * deg);
  const auto& pashr = std::get<navigation::AttitudeSample>(aiding[1]);
  EXPECT_DOUBLE_EQ(pashr.stamp, 10.001 - 0.005);
  EXPECT_LT(angle(pashr.orientation, q), 1e-3 * deg);
  const auto& hdt = std::get<navigation::HeadingSample>(aiding[2]);
  EXPECT_NEAR(hdt.heading, -2.0, 0.005 * deg);
  const auto& depth = std::get<navigation::DepthSample>(aiding[3]);
  EXPECT_DOUBLE_EQ(depth.stamp, 10.003 - 0.02);
  EXPECT_NEAR(depth.depth, 12.3456, 5e-4);
  const auto& d = std::get<navigation::DvlSample>(aiding[4]);
  EXPECT_DOUBLE_EQ(d.stamp, 10.004 - 0.05);
  EXPECT_TRUE(d.bottom_lock);
  EXPECT_LT((d.velocity - dvl.velocity).cwiseAbs().maxCoeff(), 5e-4);
  EXPECT_NEAR(d.altitude, 7.25, 5e-3);
  EXPECT_FALSE(std::get<navigation::DvlSample>(aiding[5]).bottom_lock);
  const auto& f = std::get<navigation::PositionFixSample>(aiding[6]);
  EXPECT_DOUBLE_EQ(f.stamp, 10.006 - 0.1);
  // 1e-6 arc minute is 1.9 mm of latitude.
  EXPECT_NEAR(f.position.x(), 123.456, 2e-3);
  EXPECT_NEAR(f.position.y(), -654.321, 2e-3);
  EXPECT_FALSE(f.has_down);
  EXPECT_DOUBLE_EQ(f.stddev.x(), 0.5);  // HDOP 2.0 x 0.25 m
  const NavCounters dvl_counters = suite.counters(NavStream::kDvl);
  for (std::size_t i = 0; i < dvl_counters.size; ++i) {
    const std::string name = dvl_counters.items[i].name;
    if (name != "samples" && name != "ensembles") {
      EXPECT_EQ(dvl_counters.items[i].value, 0u) << name;
    }
  }
}

TEST_F(NavSampleRecorderTest, WritesTheSensorsOwnFormats) {
  {
    NavSampleRecorder recorder(path_, sensors());
    navigation::DvlSample dvl;
    dvl.bottom_lock = true;
    dvl.velocity = {0.1, 0.2, 0.3};
    EXPECT_TRUE(recorder.recordImu(1.0, {}, {}));
    EXPECT_TRUE(recorder.recordAiding(2.0, AidingSample{dvl}));
    EXPECT_TRUE(recorder.recordAiding(3.0, AidingSample{navigation::HeadingSample{0.0, 0.5}}));
  }
  const std::vector<NavRecord> rs = records();
  ASSERT_EQ(rs.size(), 3u);
  NmeaFramer framer;
  NmeaSentence s;
  bool complete = false;
  (void)framer.push(rs[0].bytes.data(), rs[0].bytes.size(), s, complete);
  ASSERT_TRUE(complete);
  EXPECT_EQ(s.address, "VNYMR");
  EXPECT_EQ(std::string(rs[0].bytes.end() - 2, rs[0].bytes.end()), "\r\n");
  NmeaVnymr m;
  ASSERT_EQ(decodeVnymr(s, m), NmeaDecode::kOk);
  EXPECT_EQ(m.magnetic, (std::array<double, 3>{0.0, 0.0, 0.0}));
  Pd0Ensemble e;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(rs[1].bytes.data(), rs[1].bytes.size(), e, reason));
  EXPECT_EQ(e.fixed.coordinates(), Pd0Coordinates::kInstrument);
  EXPECT_EQ(e.fixed.beams, 4);
  EXPECT_DOUBLE_EQ(e.fixed.beam_angle_deg, 25.0);
  EXPECT_EQ(e.variable.ensemble_number, 1u);
  EXPECT_DOUBLE_EQ(e.bottom.range[0], 0.01);  // locked without an altitude
  EXPECT_EQ(e.skipped_types, 1);              // the profile
  EXPECT_EQ(std::string(rs[2].bytes.begin(), rs[2].bytes.end()).substr(0, 7), "$HEHDT,");
}

TEST_F(NavSampleRecorderTest, AFixWithoutAGpsIsNotRecorded) {
  NavSensorsConfig config = sensors();
  config.gps.reset();
  NavSampleRecorder recorder(path_, config);
  EXPECT_FALSE(recorder.recordAiding(1.0, AidingSample{navigation::PositionFixSample{}}));
  EXPECT_EQ(recorder.failures(), 1u);
  EXPECT_EQ(recorder.records(), 0u);
}

TEST_F(NavSampleRecorderTest, AnUnwritablePathIsARuntimeErrorNamingIt) {
  const std::string bad = path_ + ".d/missing/x.txt";
  EXPECT_THAT([&] { NavSampleRecorder r(bad, sensors()); },
              ::testing::ThrowsMessage<std::runtime_error>(::testing::HasSubstr(bad)));
}

TEST_F(NavSampleRecorderTest, RecordingAllocatesNothing) {
  NavSampleRecorder recorder(path_, sensors());
  navigation::DvlSample dvl;
  dvl.bottom_lock = true;
  navigation::PositionFixSample fix;
  fix.stddev = Eigen::Vector3d::Constant(0.25);
  ASSERT_TRUE(recorder.recordImu(0.0, {}, {}));
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 1; i <= 20; ++i) {
    const double t = 0.01 * i;
    EXPECT_TRUE(recorder.recordImu(t, {}, {}));
    EXPECT_TRUE(recorder.recordAiding(t, AidingSample{dvl}));
    EXPECT_TRUE(recorder.recordAiding(t, AidingSample{fix}));
    EXPECT_TRUE(recorder.recordAiding(t, AidingSample{navigation::DepthSample{t, 3.0}}));
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
