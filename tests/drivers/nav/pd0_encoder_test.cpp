#include "drivers/nav/pd0_encoder.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

std::uint16_t u16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8));
}

TEST(Pd0Encoder, LaysOutTheDocumentedOffsets) {
  const std::vector<std::uint8_t> b = testing::encoded(testing::testEnsemble());
  // Header: sync, length without the checksum, three types at 12, 71, 136.
  ASSERT_EQ(b.size(), 6u + 2 * 3 + 59 + 65 + 85 + 2);
  EXPECT_EQ(b[0], 0x7F);
  EXPECT_EQ(b[1], 0x7F);
  EXPECT_EQ(u16(b, 2), b.size() - 2);
  EXPECT_EQ(b[5], 3);
  const std::size_t fixed = u16(b, 6), variable = u16(b, 8), bottom = u16(b, 10);
  EXPECT_EQ(fixed, 12u);
  EXPECT_EQ(variable, fixed + 59);
  EXPECT_EQ(bottom, variable + 65);
  // Fixed leader.
  EXPECT_EQ(u16(b, fixed), 0x0000);
  EXPECT_EQ(b[fixed + 2], 51);
  EXPECT_EQ(u16(b, fixed + 4), 0x43CB);
  EXPECT_EQ(b[fixed + 8], 4);
  EXPECT_EQ(b[fixed + 25], 0x0F);
  EXPECT_EQ(b[fixed + 58], 25);
  // Variable leader: 0.01 deg, dm, 0.01 C, daPa; the Y2K clock's century.
  EXPECT_EQ(u16(b, variable), 0x0080);
  EXPECT_EQ(u16(b, variable + 2), 42);
  EXPECT_EQ(b[variable + 4], 26);
  EXPECT_EQ(u16(b, variable + 14), 1500);
  EXPECT_EQ(u16(b, variable + 16), 123);
  EXPECT_EQ(u16(b, variable + 18), 27407);
  EXPECT_EQ(static_cast<std::int16_t>(u16(b, variable + 20)), -123);
  EXPECT_EQ(static_cast<std::int16_t>(u16(b, variable + 22)), 456);
  EXPECT_EQ(u16(b, variable + 26), 1234);
  EXPECT_EQ(u16(b, variable + 48) | (u16(b, variable + 50) << 16), 12345);
  EXPECT_EQ(b[variable + 57], 20);
  EXPECT_EQ(b[variable + 58], 26);
  // Bottom track: cm with the MSB byte, mm/s.
  EXPECT_EQ(u16(b, bottom), 0x0600);
  EXPECT_EQ(u16(b, bottom + 16), 1234);
  EXPECT_EQ(u16(b, bottom + 22) + (b[bottom + 80] << 16), 70000);
  EXPECT_EQ(static_cast<std::int16_t>(u16(b, bottom + 24)), 512);
  EXPECT_EQ(static_cast<std::int16_t>(u16(b, bottom + 26)), -256);
  EXPECT_EQ(b[bottom + 32], 200);
  EXPECT_EQ(b[bottom + 40], 99);
  // Checksum: the sum of every byte before it.
  std::uint16_t sum = 0;
  for (std::size_t i = 0; i + 2 < b.size(); ++i)
    sum = static_cast<std::uint16_t>(sum + b[i]);
  EXPECT_EQ(u16(b, b.size() - 2), sum);
}

TEST(Pd0Encoder, RoundTripsThroughTheDecoder) {
  Pd0Ensemble e = testing::testEnsemble();
  e.variable.ensemble_number = 70001;  // needs the MSB byte
  e.bottom.valid[3] = false;
  const std::vector<std::uint8_t> b = testing::encoded(e, true);
  Pd0Ensemble d;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(b.data(), b.size(), d, reason));
  EXPECT_EQ(d.variable.ensemble_number, 70001u);
  EXPECT_EQ(d.skipped_types, 1);  // the profile
  EXPECT_DOUBLE_EQ(d.variable.heading_deg, 274.07);
  EXPECT_DOUBLE_EQ(d.bottom.range[3], 700.0);
  EXPECT_DOUBLE_EQ(d.bottom.velocity[1], -0.256);
  EXPECT_FALSE(d.bottom.valid[3]);
  EXPECT_EQ(d.fixed.coordinates(), Pd0Coordinates::kInstrument);
}

TEST(Pd0Encoder, SaturatesAndRefusesASmallBuffer) {
  Pd0Ensemble e = testing::testEnsemble();
  e.bottom.velocity[0] = 40.0;  // beyond +-32.767 m/s
  e.bottom.velocity[1] = -40.0;
  const std::vector<std::uint8_t> b = testing::encoded(e);
  Pd0Ensemble d;
  Pd0Reject reason{};
  ASSERT_TRUE(decodePd0(b.data(), b.size(), d, reason));
  EXPECT_DOUBLE_EQ(d.bottom.velocity[0], 32.767);
  EXPECT_DOUBLE_EQ(d.bottom.velocity[1], -32.767);  // never the bad marker
  EXPECT_TRUE(d.bottom.valid[1]);
  std::vector<std::uint8_t> small(b.size() - 1);
  EXPECT_EQ(encodePd0(e, false, small.data(), small.size()), 0u);
}

TEST(Pd0Encoder, EncodesWithoutAllocating) {
  const Pd0Ensemble e = testing::testEnsemble();
  std::vector<std::uint8_t> buffer(1024);
  const ::uvms::testing::AllocationCounter counter;
  EXPECT_GT(encodePd0(e, true, buffer.data(), buffer.size()), 0u);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
