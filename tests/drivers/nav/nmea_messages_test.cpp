#include "drivers/nav/nmea_messages.hpp"

#include <array>
#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

NmeaSentence parse(const std::string& line, NmeaFramer& framer) {
  NmeaSentence s;
  bool complete = false;
  framer.push(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), s, complete);
  EXPECT_TRUE(complete) << line;
  return s;
}

// The sentence of `body` with its checksum and line end.
std::string line(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof(tail), "*%02X\r\n", nmeaChecksum(body));
  return "$" + body + tail;
}

TEST(NmeaMessages, DecodesTheReferenceGga) {
  NmeaFramer framer;
  const NmeaSentence s =
      parse("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n", framer);
  ASSERT_EQ(nmeaKind(s), NmeaKind::kGga);
  NmeaGga g;
  ASSERT_EQ(decodeGga(s, g), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(g.utc_seconds, 12 * 3600 + 35 * 60 + 19);
  EXPECT_NEAR(g.latitude_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(g.longitude_deg, 11.0 + 31.0 / 60.0, 1e-12);
  EXPECT_EQ(g.quality, 1);
  EXPECT_EQ(g.satellites, 8);
  EXPECT_DOUBLE_EQ(g.hdop, 0.9);
  EXPECT_DOUBLE_EQ(g.altitude, 545.4);
}

TEST(NmeaMessages, DecodesTheSeapathSamples) {
  // The samples of pynmea2's types/proprietary/sxn.py, checksums included.
  NmeaFramer framer;
  NmeaAttitude a;
  const NmeaSentence att = parse("$PSXN,23,0.30,-0.97,298.57,0.13*1B\r\n", framer);
  ASSERT_EQ(nmeaKind(att), NmeaKind::kPsxn23);
  ASSERT_EQ(decodeAttitude(att, a), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(a.roll_deg, 0.30);
  EXPECT_DOUBLE_EQ(a.pitch_deg, -0.97);
  EXPECT_DOUBLE_EQ(a.heading_deg, 298.57);
  EXPECT_DOUBLE_EQ(a.heave, 0.13);
  EXPECT_EQ(nmeaKind(parse("$PSXN,20,0,0,0,0*3B\r\n", framer)), NmeaKind::kUnknown);
}

TEST(NmeaMessages, EncodedSentencesDecodeToTheSameValues) {
  NmeaFramer framer;
  std::array<char, 160> buffer{};
  NmeaGga g;
  g.utc_seconds = 3600.0 * 9 + 60 * 7 + 5.25;
  g.latitude_deg = -41.9812345;
  g.longitude_deg = -2.8234567;
  g.quality = 2;
  g.satellites = 11;
  g.hdop = 0.8;
  g.altitude = -1.5;
  std::size_t n = encodeGga(buffer.data(), buffer.size(), "GN", g);
  ASSERT_GT(n, 0u);
  NmeaGga back;
  ASSERT_EQ(decodeGga(parse(std::string(buffer.data(), n), framer), back), NmeaDecode::kOk);
  EXPECT_NEAR(back.latitude_deg, g.latitude_deg, 1e-8);
  EXPECT_NEAR(back.longitude_deg, g.longitude_deg, 1e-8);
  EXPECT_NEAR(back.utc_seconds, g.utc_seconds, 1e-3);
  EXPECT_EQ(back.quality, 2);

  NmeaAttitude a;
  a.roll_deg = -3.25;
  a.pitch_deg = 1.5;
  a.heading_deg = 359.5;
  a.heave = 0.1;
  a.roll_sd = 0.02;
  a.pitch_sd = 0.03;
  a.heading_sd = 0.2;
  n = encodePashr(buffer.data(), buffer.size(), 100.0, a);
  NmeaAttitude att;
  const NmeaSentence ashr = parse(std::string(buffer.data(), n), framer);
  ASSERT_EQ(nmeaKind(ashr), NmeaKind::kPashr);
  ASSERT_EQ(decodePashr(ashr, att), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(att.roll_deg, -3.25);
  EXPECT_DOUBLE_EQ(att.pitch_deg, 1.5);
  EXPECT_DOUBLE_EQ(att.heading_deg, 359.5);
  EXPECT_DOUBLE_EQ(att.heading_sd, 0.2);

  n = encodePrdid(buffer.data(), buffer.size(), a);
  ASSERT_EQ(decodePrdid(parse(std::string(buffer.data(), n), framer), att), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(att.pitch_deg, 1.5);

  n = encodeHdt(buffer.data(), buffer.size(), "HE", NmeaHeading{274.07});
  NmeaHeading h;
  ASSERT_EQ(decodeHdt(parse(std::string(buffer.data(), n), framer), h), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(h.heading_deg, 274.07);

  n = encodeDpt(buffer.data(), buffer.size(), "SD", NmeaDepth{12.345, 0.5});
  NmeaDepth d;
  ASSERT_EQ(decodeDpt(parse(std::string(buffer.data(), n), framer), d), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(d.depth, 12.345);
  EXPECT_DOUBLE_EQ(d.offset, 0.5);

  n = encodeXdrPressure(buffer.data(), buffer.size(), "YX", NmeaPressure{201325.0});
  NmeaPressure p;
  ASSERT_EQ(decodeXdrPressure(parse(std::string(buffer.data(), n), framer), p), NmeaDecode::kOk);
  EXPECT_NEAR(p.pascal, 201325.0, 1e-6);

  NmeaRmc r;
  r.utc_seconds = 10.0;
  r.latitude_deg = 41.5;
  r.longitude_deg = 2.25;
  r.speed_knots = 1.25;
  r.course_deg = 90.5;
  n = encodeRmc(buffer.data(), buffer.size(), "GP", r);
  NmeaRmc rb;
  ASSERT_EQ(decodeRmc(parse(std::string(buffer.data(), n), framer), rb), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(rb.speed_knots, 1.25);
  EXPECT_NEAR(rb.latitude_deg, 41.5, 1e-9);
}

// Without a fix a receiver sends the time, quality 0 and the satellites,
// the position, HDOP and altitude fields empty; it decodes as no fix.
TEST(NmeaMessages, AGgaWithoutAFixIsWrittenWithEmptyPositionFields) {
  NmeaFramer framer;
  std::array<char, 160> buffer{};
  NmeaGga g;
  g.utc_seconds = 3600.0 * 9 + 60 * 27 + 25.5;
  g.latitude_deg = 41.98;  // not written
  g.quality = 0;
  g.satellites = 3;
  const std::size_t n = encodeGga(buffer.data(), buffer.size(), "GP", g);
  ASSERT_GT(n, 0u);
  EXPECT_EQ(std::string(buffer.data(), n), line("GPGGA,092725.500,,,,,0,03,,,,,,,"));
  NmeaGga back;
  const NmeaSentence s = parse(std::string(buffer.data(), n), framer);
  EXPECT_EQ(s.field_count, 14u);
  EXPECT_EQ(decodeGga(s, back), NmeaDecode::kNoFix);
}

TEST(NmeaMessages, RejectsMalformedFieldsAndReportsNoFix) {
  NmeaFramer framer;
  NmeaGga g;
  EXPECT_EQ(decodeGga(parse(line("GPGGA,123519,,,,,0,00,,,M,,M,,"), framer), g),
            NmeaDecode::kNoFix);
  EXPECT_EQ(
      decodeGga(
          parse(line("GPGGA,123519,4807.038,X,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), framer), g),
      NmeaDecode::kMalformed);
  EXPECT_EQ(
      decodeGga(
          parse(line("GPGGA,123519,4807.0a8,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), framer), g),
      NmeaDecode::kMalformed);
  EXPECT_EQ(
      decodeGga(parse(line("GPGGA,123519,4860.000,N,01131.000,E,1,08,0.9,545.4,M,,M,,"), framer),
                g),
      NmeaDecode::kMalformed);
  NmeaRmc r;
  EXPECT_EQ(decodeRmc(parse(line("GPRMC,123519,V,,,,,,,230394,,,N"), framer), r),
            NmeaDecode::kNoFix);
  NmeaHeading h;
  EXPECT_EQ(decodeHdt(parse(line("HEHDT,,T"), framer), h), NmeaDecode::kMalformed);
  EXPECT_EQ(decodeHdt(parse(line("HEHDT,400.0,T"), framer), h), NmeaDecode::kMalformed);
  NmeaAttitude a;
  EXPECT_EQ(decodePashr(parse(line("PASHR,123519.00,10.0,T,1.0"), framer), a),
            NmeaDecode::kMalformed);
  NmeaPressure p;
  EXPECT_EQ(decodeXdrPressure(parse(line("YXXDR,C,12.0,C,TEMP"), framer), p),
            NmeaDecode::kMalformed);
}

// VN-100 User Manual UM001 rev. 2.22, section 7.2.3: the example response
// to a read of register 27 (the fields $VNYMR carries), its checksum as
// printed there.
constexpr const char* kManualRegister27 =
    "$VNRRG,27,+006.380,+000.023,-001.953,+1.0640,-0.2531,+3.0614,+00.005,+00.344,-09.758,"
    "-0.001222,-0.000450,-0.001218*4F\r\n";
// A VN-100's own $VNYMR line, as captured in robotika/osgar's
// osgar/drivers/test_imu.py.
constexpr const char* kCapturedVnymr =
    "$VNYMR,-095.878,+008.933,-009.419,+00.1785,+00.1474,+00.5479,+00.252,-03.706,-03.874,"
    "-01.012502,-00.234810,+00.247165*66\r\n";

TEST(NmeaMessages, DecodesTheVectorNavManualsRegister27Example) {
  NmeaFramer framer;
  const NmeaSentence s = parse(kManualRegister27, framer);
  ASSERT_EQ(nmeaKind(s), NmeaKind::kVnymr);
  NmeaVnymr m;
  ASSERT_EQ(decodeVnymr(s, m), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(m.yaw_deg, 6.380);
  EXPECT_DOUBLE_EQ(m.pitch_deg, 0.023);
  EXPECT_DOUBLE_EQ(m.roll_deg, -1.953);
  EXPECT_DOUBLE_EQ(m.magnetic[0], 1.0640);
  EXPECT_DOUBLE_EQ(m.magnetic[2], 3.0614);
  EXPECT_DOUBLE_EQ(m.acceleration[1], 0.344);
  EXPECT_DOUBLE_EQ(m.acceleration[2], -9.758);
  EXPECT_DOUBLE_EQ(m.angular_rate[0], -0.001222);
  EXPECT_DOUBLE_EQ(m.angular_rate[2], -0.001218);
}

TEST(NmeaMessages, EncodesVnymrInTheUnitsOwnFieldWidths) {
  NmeaFramer framer;
  NmeaVnymr m;
  ASSERT_EQ(decodeVnymr(parse(kCapturedVnymr, framer), m), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(m.yaw_deg, -95.878);
  EXPECT_DOUBLE_EQ(m.roll_deg, -9.419);
  EXPECT_DOUBLE_EQ(m.acceleration[0], 0.252);
  EXPECT_DOUBLE_EQ(m.angular_rate[0], -1.012502);
  // Written back, the line is the unit's to the byte (checksum included).
  std::array<char, 160> buffer{};
  const std::size_t n = encodeVnymr(buffer.data(), buffer.size(), m);
  EXPECT_EQ(std::string(buffer.data(), n), kCapturedVnymr);
  // Yaw is written in [-180, 180].
  m.yaw_deg = 270.0;
  const std::size_t k = encodeVnymr(buffer.data(), buffer.size(), m);
  NmeaVnymr back;
  ASSERT_EQ(decodeVnymr(parse(std::string(buffer.data(), k), framer), back), NmeaDecode::kOk);
  EXPECT_DOUBLE_EQ(back.yaw_deg, -90.0);
  EXPECT_EQ(encodeVnymr(buffer.data(), 60, m), 0u);
}

TEST(NmeaMessages, RejectsMalformedVnymr) {
  NmeaFramer framer;
  const std::string ok = "+010.000,+001.000,-002.000,+0.1,+0.2,+0.3,+0.1,+0.2,-9.8,0.01,0.02,0.03";
  NmeaVnymr m;
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR," + ok), framer), m), NmeaDecode::kOk);
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR," + ok + ",1"), framer), m), NmeaDecode::kMalformed);
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR,+010.000,+001.000"), framer), m), NmeaDecode::kMalformed);
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR,+010.000,+091.000" + ok.substr(17)), framer), m),
            NmeaDecode::kMalformed);
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR,nan" + ok.substr(8)), framer), m),
            NmeaDecode::kMalformed);
  EXPECT_EQ(decodeVnymr(parse(line("VNYMR," + ok.substr(0, ok.size() - 4) + "0x03"), framer), m),
            NmeaDecode::kMalformed);
  // Another register's reply (the manual's section 7.2.1 example) is not one.
  const NmeaSentence ypr = parse("$VNRRG,8,+006.271,+000.031,-002.000*66\r\n", framer);
  EXPECT_EQ(nmeaKind(ypr), NmeaKind::kUnknown);
  EXPECT_EQ(decodeVnymr(ypr, m), NmeaDecode::kMalformed);
}

}  // namespace
}  // namespace uvms::drivers
