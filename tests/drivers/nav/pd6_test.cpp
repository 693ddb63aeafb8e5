#include "drivers/nav/pd6.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/nav/stream_loops.hpp"

namespace uvms::drivers {
namespace {

std::vector<Pd6Record> parseAll(Pd6Parser& parser, const std::string& text, std::size_t chunk) {
  std::vector<Pd6Record> records;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = std::min(chunk, text.size() - at);
    const auto* p = reinterpret_cast<const std::uint8_t*>(text.data() + at);
    forEachRecord<Pd6Record>(parser, p, n, [&](const Pd6Record& r) { records.push_back(r); });
    at += n;
  }
  return records;
}

// One PD6 output cycle as the WorkHorse manual lays it out.
const std::string kCycle =
    ":SA, +2.34, -1.23,274.07\r\n"
    ":TS,26121709301525,35.0,+12.3,  12.3,1500.0,  0\r\n"
    ":BI,  +512,  -256,   +10,    -3,A\r\n"
    ":BS,  -256,  +512,   +10,A\r\n"
    ":BE,  +100,  +200,   -10,A\r\n"
    ":BD,      +12.34,      -56.78,       +0.12,  12.40,  0.12\r\n";

TEST(Pd6Parser, DecodesTheBottomTrackRecordsOfACycle) {
  for (std::size_t chunk : {1u, 9u, 1000u}) {
    Pd6Parser parser;
    const auto records = parseAll(parser, kCycle, chunk);
    ASSERT_EQ(records.size(), 6u) << chunk;
    EXPECT_EQ(records[0].kind, Pd6Kind::kOther);
    const Pd6Record& bi = records[2];
    EXPECT_EQ(bi.kind, Pd6Kind::kBi);
    EXPECT_TRUE(bi.good);
    EXPECT_DOUBLE_EQ(bi.velocity[0], 0.512);
    EXPECT_DOUBLE_EQ(bi.velocity[1], -0.256);
    EXPECT_DOUBLE_EQ(bi.velocity[3], -0.003);
    EXPECT_EQ(records[3].kind, Pd6Kind::kBs);
    EXPECT_DOUBLE_EQ(records[4].velocity[2], -0.010);
    const Pd6Record& bd = records[5];
    EXPECT_EQ(bd.kind, Pd6Kind::kBd);
    EXPECT_DOUBLE_EQ(bd.distance[1], -56.78);
    EXPECT_DOUBLE_EQ(bd.range, 12.40);
    EXPECT_DOUBLE_EQ(bd.time_since_good, 0.12);
  }
}

TEST(Pd6Parser, MarksLostBottomAndRejectsMalformedLines) {
  Pd6Parser parser;
  const auto records = parseAll(parser,
                                "noise:BI,-32768,-32768,-32768,-32768,V\r\n"
                                ":BI,+1,+2,+3,A\r\n"     // one velocity short
                                ":BI,+1,+2,+3,+4,X\r\n"  // bad status
                                ":BE,+1,+2,+x,A\r\n"     // not a number
                                ":BI,+5,+6,+7,+8,A\r\n",
                                7);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_FALSE(records[0].good);
  EXPECT_TRUE(records[1].good);
  EXPECT_EQ(parser.rejects()[static_cast<int>(Pd6Reject::kMalformed)], 3u);
  EXPECT_EQ(parser.rejects()[static_cast<int>(Pd6Reject::kGarbage)], 1u);
}

// Found by tests/fuzz/fuzz_pd6: a damaged line's six-digit velocity
// (-500 m/s) was delivered as a good measurement.
TEST(Pd6Parser, RejectsAVelocityBeyondSixteenBits) {
  Pd6Parser parser;
  const auto records = parseAll(parser,
                                ":BI,+20,-500100,+2,+1,A\r\n"
                                ":BS,+32767,-32767,+0,A\r\n"
                                ":BE,+32768,+0,+0,A\r\n",
                                64);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].kind, Pd6Kind::kBs);
  EXPECT_DOUBLE_EQ(records[0].velocity[0], 32.767);
  EXPECT_EQ(parser.rejects()[static_cast<int>(Pd6Reject::kMalformed)], 2u);
}

}  // namespace
}  // namespace uvms::drivers
