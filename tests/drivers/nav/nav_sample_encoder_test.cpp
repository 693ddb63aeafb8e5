#include "drivers/nav/nav_sample_encoder.hpp"

#include <string>

#include <gtest/gtest.h>

#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/pd0.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

using navigation::AidingSample;

NavSensorsConfig sensors() {
  NavSensorsConfig c;
  DvlDriverConfig dvl;
  dvl.beam_angle_deg = 30.0;
  c.dvl = dvl;
  NmeaDriverConfig gps;
  gps.origin_latitude = 41.98;
  gps.origin_longitude = 2.82;
  gps.fix_stddev = 0.25;
  c.gps = gps;
  return c;
}

// The sentence's fields view the framer's line: the caller keeps the framer.
NmeaSentence sentence(NmeaFramer& framer, const EncodedNavSample& e) {
  NmeaSentence s;
  bool complete = false;
  (void)framer.push(e.bytes.data(), e.size, s, complete);
  EXPECT_TRUE(complete);
  return s;
}

std::string text(const EncodedNavSample& e) {
  return std::string(reinterpret_cast<const char*>(e.bytes.data()), e.size);
}

TEST(NavSampleEncoder, EachSampleGoesOnItsSensorsStreamInItsFormat) {
  NavSampleEncoder encoder(sensors());
  EncodedNavSample e;
  ASSERT_TRUE(encoder.encodeImu({}, {}, e));
  EXPECT_EQ(e.stream, NavStream::kImu);
  EXPECT_EQ(text(e).substr(0, 7), "$VNYMR,");
  ASSERT_TRUE(encoder.encodeAiding(1.0, AidingSample{navigation::AttitudeSample{}}, e));
  EXPECT_EQ(e.stream, NavStream::kAhrs);
  EXPECT_EQ(text(e).substr(0, 7), "$PASHR,");
  ASSERT_TRUE(encoder.encodeAiding(1.0, AidingSample{navigation::HeadingSample{0.0, 0.5}}, e));
  EXPECT_EQ(e.stream, NavStream::kAhrs);
  EXPECT_EQ(text(e).substr(0, 7), "$HEHDT,");
  ASSERT_TRUE(encoder.encodeAiding(1.0, AidingSample{navigation::DepthSample{0.0, 4.5}}, e));
  EXPECT_EQ(e.stream, NavStream::kDepth);
  EXPECT_EQ(text(e).substr(0, 19), "$YXDPT,4.500,0.000*");
  navigation::PositionFixSample fix;
  fix.stddev = Eigen::Vector3d::Constant(0.5);
  ASSERT_TRUE(encoder.encodeAiding(1.0, AidingSample{fix}, e));
  EXPECT_EQ(e.stream, NavStream::kGps);
  EXPECT_EQ(text(e).substr(0, 7), "$GPGGA,");
  ASSERT_TRUE(encoder.encodeAiding(1.0, AidingSample{navigation::DvlSample{}}, e));
  EXPECT_EQ(e.stream, NavStream::kDvl);
  EXPECT_EQ(e.bytes[0], 0x7F);  // PD0 header ID
  EXPECT_EQ(e.bytes[1], 0x7F);
}

TEST(NavSampleEncoder, TheWireTimeIsTheTimeOfDayOfTheSentencesAndTheEnsemble) {
  NavSampleEncoder encoder(sensors());
  EncodedNavSample e;
  const double t = 86400.0 + 3600.0 * 13 + 60.0 * 7 + 9.25;  // day 2, 13:07:09.25
  ASSERT_TRUE(encoder.encodeAiding(t, AidingSample{navigation::AttitudeSample{}}, e));
  EXPECT_EQ(text(e).substr(0, 18), "$PASHR,130709.250,");
  navigation::PositionFixSample fix;
  fix.stddev = Eigen::Vector3d::Constant(0.25);
  ASSERT_TRUE(encoder.encodeAiding(t, AidingSample{fix}, e));
  NmeaFramer framer;
  NmeaGga gga;
  ASSERT_EQ(decodeGga(sentence(framer, e), gga), NmeaDecode::kOk);
  EXPECT_NEAR(gga.utc_seconds, 3600.0 * 13 + 60.0 * 7 + 9.25, 1e-6);
  EXPECT_NEAR(gga.latitude_deg, 41.98, 1e-7);  // the origin
  EXPECT_NEAR(gga.hdop, 1.0, 1e-9);
  ASSERT_TRUE(encoder.encodeAiding(t, AidingSample{navigation::DvlSample{}}, e));
  Pd0Ensemble ensemble;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(e.bytes.data(), e.size, ensemble, reason));
  EXPECT_EQ(ensemble.variable.rtc[3], 13);
  EXPECT_EQ(ensemble.variable.rtc[4], 7);
  EXPECT_EQ(ensemble.variable.rtc[5], 9);
  EXPECT_EQ(ensemble.variable.rtc[6], 25);
  EXPECT_DOUBLE_EQ(ensemble.fixed.beam_angle_deg, 30.0);  // the configured one
}

// A sample without a fix goes on the wire as a receiver without one sends
// it: GGA quality 0, no position; the drivers read it back as no fix.
TEST(NavSampleEncoder, AFixlessSampleIsAGgaOfQualityZeroWithoutPosition) {
  NavSampleEncoder encoder(sensors());
  EncodedNavSample e;
  navigation::PositionFixSample none;
  none.position = Eigen::Vector3d(10.0, 20.0, 0.0);
  none.fix = false;
  const double t = 3600.0 * 13 + 60.0 * 7 + 9.25;
  ASSERT_TRUE(encoder.encodeAiding(t, AidingSample{none}, e));
  EXPECT_EQ(e.stream, NavStream::kGps);
  EXPECT_EQ(text(e).substr(0, 34), "$GPGGA,130709.250,,,,,0,00,,,,,,,*");
  NmeaFramer framer;
  NmeaGga gga;
  EXPECT_EQ(decodeGga(sentence(framer, e), gga), NmeaDecode::kNoFix);
}

TEST(NavSampleEncoder, EnsemblesAreNumberedInOrder) {
  NavSampleEncoder encoder(sensors());
  EncodedNavSample e;
  for (std::uint32_t n = 1; n <= 3; ++n) {
    ASSERT_TRUE(encoder.encodeAiding(0.0, AidingSample{navigation::DvlSample{}}, e));
    Pd0Ensemble ensemble;
    Pd0Reject reason{};
    ASSERT_TRUE(decodePd0(e.bytes.data(), e.size, ensemble, reason));
    EXPECT_EQ(ensemble.variable.ensemble_number, n);
  }
}

TEST(NavSampleEncoder, AFixWithoutAGpsIsNotEncoded) {
  NavSensorsConfig config = sensors();
  config.gps.reset();
  NavSampleEncoder encoder(config);
  EncodedNavSample e;
  EXPECT_FALSE(encoder.encodeAiding(1.0, AidingSample{navigation::PositionFixSample{}}, e));
  EXPECT_EQ(e.size, 0u);
}

TEST(NavSampleEncoder, EncodingAllocatesNothing) {
  NavSampleEncoder encoder(sensors());
  EncodedNavSample e;
  navigation::PositionFixSample fix;
  fix.stddev = Eigen::Vector3d::Constant(0.25);
  ASSERT_TRUE(encoder.encodeImu({}, {}, e));
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 20; ++i) {
    EXPECT_TRUE(encoder.encodeImu({}, {}, e));
    EXPECT_TRUE(encoder.encodeAiding(0.01 * i, AidingSample{navigation::DvlSample{}}, e));
    EXPECT_TRUE(encoder.encodeAiding(0.01 * i, AidingSample{fix}, e));
    EXPECT_TRUE(encoder.encodeAiding(0.01 * i, AidingSample{navigation::AttitudeSample{}}, e));
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
