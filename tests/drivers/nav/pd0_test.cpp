#include "drivers/nav/pd0.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

using testing::encoded;
using testing::testEnsemble;

void putU16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

// Fixes up the checksum after a test edited the first `length` bytes.
void checksum(std::vector<std::uint8_t>& b, std::size_t length) {
  std::uint16_t sum = 0;
  for (std::size_t i = 0; i < length; ++i)
    sum = static_cast<std::uint16_t>(sum + b[i]);
  putU16(b, length, sum);
}

TEST(Pd0, DecodesLeadersAndBottomTrack) {
  const std::vector<std::uint8_t> bytes = encoded(testEnsemble());
  Pd0Ensemble e;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(bytes.data(), bytes.size(), e, reason));
  ASSERT_TRUE(e.has_fixed && e.has_variable && e.has_bottom);
  EXPECT_EQ(e.fixed.firmware_version, 51);
  EXPECT_EQ(e.fixed.beams, 4);
  EXPECT_EQ(e.fixed.coordinates(), Pd0Coordinates::kInstrument);
  EXPECT_DOUBLE_EQ(e.fixed.beam_angle_deg, 25.0);
  EXPECT_EQ(e.variable.ensemble_number, 42u);
  EXPECT_DOUBLE_EQ(e.variable.heading_deg, 274.07);
  EXPECT_DOUBLE_EQ(e.variable.pitch_deg, -1.23);
  EXPECT_DOUBLE_EQ(e.variable.roll_deg, 4.56);
  EXPECT_DOUBLE_EQ(e.variable.depth, 12.3);
  EXPECT_DOUBLE_EQ(e.variable.temperature_c, 12.34);
  EXPECT_DOUBLE_EQ(e.variable.sound_speed, 1500.0);
  EXPECT_DOUBLE_EQ(e.variable.pressure_pa, 123450.0);
  EXPECT_EQ(e.variable.rtc[0], 26);
  EXPECT_DOUBLE_EQ(e.bottom.range[0], 12.34);
  EXPECT_DOUBLE_EQ(e.bottom.range[3], 700.0);  // needs the range MSB byte
  EXPECT_DOUBLE_EQ(e.bottom.velocity[0], 0.512);
  EXPECT_DOUBLE_EQ(e.bottom.velocity[1], -0.256);
  EXPECT_TRUE(e.bottom.valid[3]);
  EXPECT_EQ(e.bottom.correlation[2], 200);
  EXPECT_EQ(e.skipped_types, 0);
}

TEST(Pd0, MarksBadVelocitiesAndSkipsUnknownTypesByOffset) {
  Pd0Ensemble f = testEnsemble();
  f.bottom.valid[2] = false;
  f.fixed.coordinate_transform = 0x1F;  // earth
  const std::vector<std::uint8_t> bytes = encoded(f, true);
  Pd0Ensemble e;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(bytes.data(), bytes.size(), e, reason));
  EXPECT_FALSE(e.bottom.valid[2]);
  EXPECT_TRUE(e.bottom.valid[1]);
  EXPECT_EQ(e.skipped_types, 1);
  EXPECT_EQ(e.fixed.coordinates(), Pd0Coordinates::kEarth);
  EXPECT_DOUBLE_EQ(e.bottom.range[0], 12.34);
}

TEST(Pd0, RejectsBadChecksumOffsetsAndTruncatedTypes) {
  Pd0Ensemble e;
  Pd0Reject reason{};
  std::vector<std::uint8_t> bytes = encoded(testEnsemble());
  bytes[40] ^= 0x01;
  EXPECT_FALSE(decodePd0(bytes.data(), bytes.size(), e, reason));
  EXPECT_EQ(reason, Pd0Reject::kBadChecksum);

  // An offset beyond the ensemble (checksum fixed up to match).
  bytes = encoded(testEnsemble());
  const std::size_t length = bytes.size() - 2;
  putU16(bytes, 10, static_cast<std::uint16_t>(length + 10));
  checksum(bytes, length);
  EXPECT_FALSE(decodePd0(bytes.data(), bytes.size(), e, reason));
  EXPECT_EQ(reason, Pd0Reject::kBadOffsets);

  // Bottom track cut to 20 bytes: its fields are not all there.
  bytes = encoded(testEnsemble());
  const std::size_t bottom = bytes[10] | (bytes[11] << 8);
  bytes.resize(bottom + 20 + 2);
  putU16(bytes, 2, static_cast<std::uint16_t>(bottom + 20));
  checksum(bytes, bottom + 20);
  EXPECT_FALSE(decodePd0(bytes.data(), bytes.size(), e, reason));
  EXPECT_EQ(reason, Pd0Reject::kTruncatedType);
}

TEST(Pd0Framer, ReassemblesChunksAndResynchronizesAfterGarbage) {
  std::vector<std::uint8_t> stream{0x01, 0x7F, 0x02, 0x7F, 0x7F, 0xFF};  // garbage, a false start
  const std::vector<std::uint8_t> first = encoded(testEnsemble());
  Pd0Ensemble f2 = testEnsemble();
  f2.variable.ensemble_number = 43;
  std::vector<std::uint8_t> corrupt = encoded(f2);
  corrupt[30] ^= 0x10;
  Pd0Ensemble f3 = testEnsemble();
  f3.variable.ensemble_number = 44;
  const std::vector<std::uint8_t> third = encoded(f3);
  stream.insert(stream.end(), first.begin(), first.end());
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), third.begin(), third.end());

  for (std::size_t chunk : {1u, 7u, 64u, 4096u}) {
    Pd0Framer framer;
    std::vector<std::uint32_t> numbers;
    Pd0Ensemble e;
    for (std::size_t at = 0; at < stream.size();) {
      const std::size_t n = std::min(chunk, stream.size() - at);
      std::size_t taken = 0;
      while (taken < n) {
        taken += framer.feed(stream.data() + at + taken, n - taken);
        while (framer.next(e))
          numbers.push_back(e.variable.ensemble_number);
      }
      at += n;
    }
    EXPECT_EQ(numbers, (std::vector<std::uint32_t>{42, 44})) << "chunk " << chunk;
    EXPECT_GE(framer.rejects()[static_cast<int>(Pd0Reject::kBadChecksum)], 1u);
    EXPECT_GT(framer.rejects()[static_cast<int>(Pd0Reject::kGarbageBytes)], 0u);
    EXPECT_EQ(framer.ensembles(), 2u);
  }
}

TEST(Pd0Framer, FindsEveryEnsembleInRandomBytes) {
  // Random bytes (with many 0x7F, so false starts with random lengths)
  // between ensembles: each ensemble still comes out, nothing else does.
  std::mt19937 rng(4);
  std::vector<std::uint8_t> stream;
  std::vector<std::uint32_t> expected;
  for (std::uint16_t k = 0; k < 50; ++k) {
    const std::size_t garbage = rng() % 3000;
    for (std::size_t i = 0; i < garbage; ++i) {
      stream.push_back(rng() % 4 == 0 ? 0x7F : static_cast<std::uint8_t>(rng()));
    }
    Pd0Ensemble f = testEnsemble();
    f.variable.ensemble_number = k;
    const std::vector<std::uint8_t> e = encoded(f);
    stream.insert(stream.end(), e.begin(), e.end());
    expected.push_back(k);
  }
  // A live stream goes on; here 4 kB of zeros after the last ensemble let a
  // false start that claims bytes beyond it fail, as later data would.
  stream.insert(stream.end(), Pd0Framer::kCapacity, 0x00);
  Pd0Framer framer;
  Pd0Ensemble e;
  std::vector<std::uint32_t> found;
  for (std::size_t at = 0; at < stream.size();) {
    at += framer.feed(stream.data() + at, std::min<std::size_t>(97, stream.size() - at));
    while (framer.next(e))
      found.push_back(e.variable.ensemble_number);
  }
  // A false start whose length field spans the next real ensemble delays
  // it until the false one fails its checksum; it is never lost unless the
  // random bytes happen to checksum correctly (1 in 65536 per false start).
  EXPECT_EQ(found, expected);
}

TEST(Pd0Framer, DecodesWithoutAllocating) {
  const std::vector<std::uint8_t> bytes = encoded(testEnsemble());
  Pd0Framer framer;
  Pd0Ensemble e;
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) {
    std::size_t at = 0;
    while (at < bytes.size())
      at += framer.feed(bytes.data() + at, bytes.size() - at);
    EXPECT_TRUE(framer.next(e));
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
