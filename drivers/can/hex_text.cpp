#include "drivers/can/hex_text.hpp"

namespace uvms::drivers {
namespace {

int hexDigit(char c) noexcept {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  return -1;
}

}  // namespace

char* writeHex(std::uint32_t value, std::size_t digits, char* out) noexcept {
  constexpr char kHex[] = "0123456789ABCDEF";
  for (std::size_t i = 0; i < digits; ++i) {
    *out++ = kHex[(value >> (4 * (digits - 1 - i))) & 0xFU];
  }
  return out;
}

char* writeHexBytes(const std::uint8_t* bytes, std::size_t size, char* out) noexcept {
  for (std::size_t i = 0; i < size; ++i) {
    out = writeHex(bytes[i], 2, out);
  }
  return out;
}

bool parseHex(const char* text, std::size_t digits, std::uint32_t& value) noexcept {
  value = 0;
  for (std::size_t i = 0; i < digits; ++i) {
    const int digit = hexDigit(text[i]);
    if (digit < 0) {
      return false;
    }
    value = (value << 4) | static_cast<std::uint32_t>(digit);
  }
  return true;
}

bool parseHexBytes(const char* text, std::size_t size, std::uint8_t* bytes) noexcept {
  for (std::size_t i = 0; i < size; ++i) {
    std::uint32_t byte = 0;
    if (!parseHex(text + 2 * i, 2, byte)) {
      return false;
    }
    bytes[i] = static_cast<std::uint8_t>(byte);
  }
  return true;
}

}  // namespace uvms::drivers
