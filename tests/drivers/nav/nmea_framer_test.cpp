#include "drivers/nav/nmea_framer.hpp"

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/nav/stream_loops.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

// The NMEA 0183 GGA example every reference quotes (gpsd's "NMEA
// Revealed", NovAtel's manuals): its checksum 47 is part of the example.
const std::string kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n";

std::vector<std::string> frame(NmeaFramer& framer, const std::string& bytes, std::size_t chunk) {
  std::vector<std::string> addresses;
  for (std::size_t at = 0; at < bytes.size();) {
    const std::size_t n = std::min(chunk, bytes.size() - at);
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes.data() + at);
    forEachRecord<NmeaSentence>(framer, p, n,
                                [&](const NmeaSentence& s) { addresses.emplace_back(s.address); });
    at += n;
  }
  return addresses;
}

TEST(NmeaFramer, ChecksumIsTheXorBetweenDollarAndStar) {
  EXPECT_EQ(nmeaChecksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
}

TEST(NmeaFramer, SplitsFieldsIncludingEmptyOnes) {
  NmeaFramer framer;
  NmeaSentence s;
  bool complete = false;
  const auto* p = reinterpret_cast<const std::uint8_t*>(kGga.data());
  // Consumed up to the CR that ends the sentence; the LF is for the next call.
  EXPECT_EQ(framer.push(p, kGga.size(), s, complete), kGga.size() - 1);
  ASSERT_TRUE(complete);
  EXPECT_EQ(s.address, "GPGGA");
  ASSERT_EQ(s.field_count, 14u);
  EXPECT_EQ(s.fields[0], "123519");
  EXPECT_EQ(s.fields[8], "545.4");
  EXPECT_EQ(s.fields[12], "");
  EXPECT_EQ(s.fields[13], "");
}

TEST(NmeaFramer, SurvivesChunkingGarbageAndBadSentences) {
  std::string bad_checksum = kGga;
  bad_checksum[bad_checksum.size() - 3] = '8';
  const std::string stream = "\x01\x02garbage" + kGga + "$GPHDT,274.07,T\r\n" + bad_checksum +
                             "$GPGGA,1,2*zz\r\n" + "$GPGGA,12" + kGga + std::string(200, 'x') +
                             "\n" + kGga;
  for (std::size_t chunk : {1u, 5u, 33u, 1000u}) {
    NmeaFramer framer;
    EXPECT_EQ(frame(framer, stream, chunk), (std::vector<std::string>{"GPGGA", "GPGGA", "GPGGA"}))
        << chunk;
    const auto& r = framer.rejects();
    EXPECT_EQ(r[static_cast<int>(NmeaReject::kNoChecksum)], 2u);  // HDT, cut "$GPGGA,12"
    EXPECT_EQ(r[static_cast<int>(NmeaReject::kBadChecksum)], 2u);
    EXPECT_EQ(r[static_cast<int>(NmeaReject::kGarbage)], 2u);
  }
}

TEST(NmeaFramer, FindsEverySentenceInRandomBytes) {
  std::mt19937 rng(6);
  std::string stream;
  for (int k = 0; k < 200; ++k) {
    const std::size_t garbage = rng() % 300;
    for (std::size_t i = 0; i < garbage; ++i) {
      const char c = static_cast<char>(rng() % 128);
      stream.push_back(c == '$' ? '#' : c);  // a '$' would start a sentence the GGA cuts
    }
    stream += "\r\n" + kGga;
  }
  NmeaFramer framer;
  EXPECT_EQ(frame(framer, stream, 61).size(), 200u);
}

TEST(NmeaFramer, RejectsOverlongLines) {
  NmeaFramer framer;
  const std::string stream = "$GP" + std::string(300, 'A') + "*00\r\n" + kGga;
  EXPECT_EQ(frame(framer, stream, 64), std::vector<std::string>{"GPGGA"});
  EXPECT_EQ(framer.rejects()[static_cast<int>(NmeaReject::kTooLong)], 1u);
}

TEST(NmeaFramer, FramesWithoutAllocating) {
  NmeaFramer framer;
  const auto* p = reinterpret_cast<const std::uint8_t*>(kGga.data());
  const ::uvms::testing::AllocationCounter counter;
  std::size_t fields = 0;
  for (int i = 0; i < 100; ++i) {
    forEachRecord<NmeaSentence>(framer, p, kGga.size(),
                                [&](const NmeaSentence& s) { fields += s.field_count; });
  }
  EXPECT_EQ(fields, 1400u);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(framer.sentences(), 100u);
}

}  // namespace
}  // namespace uvms::drivers
