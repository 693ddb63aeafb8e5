// Hexadecimal text of CAN identifiers and bytes: upper-case output, either
// case on input, exact digit counts, refusal of anything else.

#include "drivers/can/hex_text.hpp"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

TEST(HexText, WritesUpperCaseDigitsMostSignificantFirst) {
  char out[16] = {};
  EXPECT_EQ(writeHex(0x1FFFFFFFU, 8, out), out + 8);
  EXPECT_EQ(std::string(out, 8), "1FFFFFFF");
  EXPECT_EQ(writeHex(0x7A5U, 3, out), out + 3);
  EXPECT_EQ(std::string(out, 3), "7A5");
  // Only the low digits are written.
  EXPECT_EQ(writeHex(0xABCDU, 2, out), out + 2);
  EXPECT_EQ(std::string(out, 2), "CD");
  const std::uint8_t bytes[3] = {0x00, 0xBE, 0x0F};
  EXPECT_EQ(writeHexBytes(bytes, 3, out), out + 6);
  EXPECT_EQ(std::string(out, 6), "00BE0F");
}

TEST(HexText, ReadsEitherCaseAndRefusesOtherCharacters) {
  std::uint32_t value = 0;
  EXPECT_TRUE(parseHex("1fFfFfFf", 8, value));
  EXPECT_EQ(value, 0x1FFFFFFFU);
  EXPECT_TRUE(parseHex("7a5#", 3, value));  // reads exactly the digits asked for
  EXPECT_EQ(value, 0x7A5U);
  EXPECT_FALSE(parseHex("7g5", 3, value));
  EXPECT_FALSE(parseHex("7 5", 3, value));
  EXPECT_FALSE(parseHex("/", 1, value));  // the characters next to '0'-'9'
  EXPECT_FALSE(parseHex(":", 1, value));
  EXPECT_FALSE(parseHex("@", 1, value));  // and to 'A'-'F', 'a'-'f'
  EXPECT_FALSE(parseHex("G", 1, value));
  EXPECT_FALSE(parseHex("`", 1, value));
  EXPECT_FALSE(parseHex("g", 1, value));
  std::uint8_t bytes[3] = {};
  EXPECT_TRUE(parseHexBytes("00be0F", 3, bytes));
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0xBE);
  EXPECT_EQ(bytes[2], 0x0F);
  EXPECT_FALSE(parseHexBytes("00bx0F", 3, bytes));
}

}  // namespace
}  // namespace uvms::drivers
