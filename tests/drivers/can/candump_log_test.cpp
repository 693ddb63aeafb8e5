// candump -l lines as can-utils writes them (lib.c sprint_canframe and
// candump's "(%010ld.%06ld) %s" prefix), file round trips and a fuzz run.

#include "drivers/can/candump_log.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

std::string line(const CanFrame& frame, double stamp, const char* channel = "can0") {
  char out[128];
  const std::size_t n = formatCandumpLine(frame, stamp, channel, out, sizeof(out));
  return std::string(out, n);
}

TEST(CandumpFormat, WritesWhatCanUtilsWrites) {
  CanFrame f;
  f.id = 0x12345678;
  f.extended = true;
  f.dlc = 4;
  f.data = {0xDE, 0xAD, 0xBE, 0xEF};
  EXPECT_EQ(line(f, 1436509052.249713), "(1436509052.249713) can0 12345678#DEADBEEF\n");
  CanFrame s;
  s.id = 0x123;
  s.dlc = 0;
  EXPECT_EQ(line(s, 0.5, "vcan0"), "(0.500000) vcan0 123#\n");
  s.remote = true;
  EXPECT_EQ(line(s, 0.5), "(0.500000) can0 123#R\n");
  CanFrame low;  // an extended id below 0x800 keeps 8 digits
  low.id = 0x7F;
  low.extended = true;
  low.dlc = 1;
  low.data[0] = 0x05;
  EXPECT_EQ(line(low, 2.0), "(2.000000) can0 0000007F#05\n");
  CanFrame error;
  error.error = true;
  error.id = 0x40;  // CAN_ERR_BUSOFF
  error.dlc = 8;
  EXPECT_EQ(line(error, 3.0), "(3.000000) can0 20000040#0000000000000000\n");
}

// Found by tests/fuzz/fuzz_candump_log: a remote frame's DLC was dropped
// ("7FF#R8" was written back as "7FF#R", read as DLC 0).
TEST(CandumpFormat, RemoteFrameKeepsItsLength) {
  CanFrame request;
  request.id = 0x7FF;
  request.remote = true;
  request.dlc = 8;
  const std::string text = line(request, 1.5);
  EXPECT_EQ(text, "(1.500000) can0 7FF#R8\n");
  CandumpRecord back;
  ASSERT_TRUE(parseCandumpLine(text, back));
  EXPECT_TRUE(sameFrame(back.frame, request));
}

// Found by tests/fuzz/fuzz_candump_log: an error frame with bits above
// its 29 class bits was accepted, then written back without them.
TEST(CandumpFormat, RejectsErrorFramesBeyondTheErrorMask) {
  CandumpRecord r;
  EXPECT_FALSE(parseCandumpLine("(1.0) can0 68038748#4D000000000000C4", r));
  ASSERT_TRUE(parseCandumpLine("(1.0) can0 28038748#4D000000000000C4", r));
  EXPECT_TRUE(r.frame.error);
  EXPECT_EQ(r.frame.id, 0x08038748U);
}

TEST(CandumpFormat, ParsesCanUtilsAndPythonCanLines) {
  CandumpRecord r;
  ASSERT_TRUE(parseCandumpLine("(1436509052.249713) can0 12345678#DEADBEEF\n", r));
  EXPECT_DOUBLE_EQ(r.stamp, 1436509052.249713);
  EXPECT_EQ(r.channel, "can0");
  EXPECT_TRUE(r.frame.extended);
  EXPECT_EQ(r.frame.id, 0x12345678U);
  EXPECT_EQ(r.frame.dlc, 4);
  EXPECT_EQ(r.frame.data[3], 0xEF);
  ASSERT_TRUE(parseCandumpLine("(0000000001.000000) slcan0 7FF#R", r));
  EXPECT_TRUE(r.frame.remote);
  EXPECT_FALSE(r.frame.extended);
  ASSERT_TRUE(parseCandumpLine("(1.0) can0 123#R3", r));
  EXPECT_EQ(r.frame.dlc, 3);
  ASSERT_TRUE(parseCandumpLine("(10.500000) can1 321#090807 R", r));  // python-can
  EXPECT_EQ(r.frame.dlc, 3);
  EXPECT_FALSE(parseCandumpLine("(10.5) can1 321#090807 X", r));
  ASSERT_TRUE(parseCandumpLine("(1.5) can1 20000080#0000000000000000", r));
  EXPECT_TRUE(r.frame.error);
  EXPECT_EQ(r.frame.id, 0x80U);
  for (const char* bad :
       {"", "1.0 can0 123#00", "(x) can0 123#00", "(1.0) can0 12#00", "(1.0) can0 123#0",
        "(1.0) can0 800#", "(1.0) can0 123#001122334455667788", "(1.0) can0 123##0112",
        "(1.0) can0", "(1.0) can0 1G3#"}) {
    EXPECT_FALSE(parseCandumpLine(bad, r)) << bad;
  }
}

TEST(CandumpFile, RoundTripAndSkipsBadLines) {
  const std::string path = ::testing::TempDir() + "/uvms_candump_test.log";
  {
    CandumpWriter writer(path, "can0");
    for (int i = 0; i < 100; ++i) {
      CanFrame f;
      f.id = static_cast<std::uint32_t>(0x100 + i);
      f.extended = i % 2 == 1;
      f.dlc = static_cast<std::uint8_t>(i % 9);
      for (int b = 0; b < f.dlc; ++b) {
        f.data[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(i + b);
      }
      writer.write(f, 10.0 + 0.01 * i);
    }
  }
  {
    std::ofstream append(path, std::ios::app);
    append << "garbage line\n\n(11.0) can0 123#01\n";
  }
  CandumpReader reader(path);
  CandumpRecord r;
  int count = 0;
  while (reader.next(r)) {
    if (count < 100) {
      EXPECT_EQ(r.frame.id, static_cast<std::uint32_t>(0x100 + count));
      EXPECT_EQ(r.frame.extended, count % 2 == 1);
      EXPECT_EQ(r.frame.dlc, count % 9);
      EXPECT_NEAR(r.stamp, 10.0 + 0.01 * count, 1e-6);
    }
    ++count;
  }
  EXPECT_EQ(count, 101);
  EXPECT_EQ(reader.malformedLines(), 1U);
  std::remove(path.c_str());
}

TEST(CandumpFuzz, RandomLinesNeverBreakTheParser) {
  std::mt19937 rng(5);
  const std::string alphabet = "()#. 0123456789ABCDEFRrcanx\n";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  std::uniform_int_distribution<int> length(0, 60);
  CandumpRecord r;
  int parsed = 0;
  for (int i = 0; i < 100000; ++i) {
    std::string text = "(1.0) can0 ";
    if (i % 3 == 0) {
      text.clear();
    }
    const int n = length(rng);
    for (int k = 0; k < n; ++k) {
      text += alphabet[pick(rng)];
    }
    if (parseCandumpLine(text, r)) {
      ++parsed;
      ASSERT_LE(r.frame.dlc, 8);
    }
  }
  EXPECT_GT(parsed, 0);
}

}  // namespace
}  // namespace uvms::drivers
