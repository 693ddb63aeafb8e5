#include "drivers/can/slcan_codec.hpp"

#include "drivers/can/hex_text.hpp"

namespace uvms::drivers {

int slcanBitrateCode(int bitrate) noexcept {
  switch (bitrate) {
    case 10000:
      return 0;
    case 20000:
      return 1;
    case 50000:
      return 2;
    case 100000:
      return 3;
    case 125000:
      return 4;
    case 250000:
      return 5;
    case 500000:
      return 6;
    case 800000:
      return 7;
    case 1000000:
      return 8;
    default:
      return -1;
  }
}

std::size_t formatSlcanFrame(const CanFrame& frame, char* out, std::size_t capacity) noexcept {
  if (frame.error || frame.dlc > 8 || (frame.extended ? frame.id > 0x1FFFFFFF : frame.id > 0x7FF)) {
    return 0;
  }
  const std::size_t id_digits = frame.extended ? 8 : 3;
  const std::size_t data_digits = frame.remote ? 0 : 2U * frame.dlc;
  const std::size_t length = 1 + id_digits + 1 + data_digits + 1;
  if (capacity < length) {
    return 0;
  }
  char* at = out;
  *at++ = frame.remote ? (frame.extended ? 'R' : 'r') : (frame.extended ? 'T' : 't');
  at = writeHex(frame.id, id_digits, at);
  *at++ = static_cast<char>('0' + frame.dlc);
  if (!frame.remote) {
    at = writeHexBytes(frame.data.data(), frame.dlc, at);
  }
  *at++ = '\r';
  return static_cast<std::size_t>(at - out);
}

SlcanLine parseSlcanLine(const char* line, std::size_t length, CanFrame& frame) noexcept {
  if (length == 0) {
    return SlcanLine::kAck;
  }
  const char kind = line[0];
  if ((kind == 'z' || kind == 'Z') && length == 1) {
    return SlcanLine::kAck;
  }
  if (kind != 't' && kind != 'T' && kind != 'r' && kind != 'R') {
    return SlcanLine::kOther;
  }
  const bool extended = kind == 'T' || kind == 'R';
  const bool remote = kind == 'r' || kind == 'R';
  const std::size_t id_digits = extended ? 8 : 3;
  if (length < 1 + id_digits + 1) {
    return SlcanLine::kMalformed;
  }
  std::uint32_t id = 0;
  if (!parseHex(line + 1, id_digits, id) || id > (extended ? 0x1FFFFFFFU : 0x7FFU)) {
    return SlcanLine::kMalformed;
  }
  std::uint32_t dlc = 0;
  if (!parseHex(line + 1 + id_digits, 1, dlc) || dlc > 8) {
    return SlcanLine::kMalformed;
  }
  const std::size_t data_digits = remote ? 0 : 2U * dlc;
  const std::size_t frame_length = 1 + id_digits + 1 + data_digits;
  // Exactly the frame, or the frame plus a 4-digit adapter timestamp.
  if (length != frame_length && length != frame_length + 4) {
    return SlcanLine::kMalformed;
  }
  CanFrame decoded;
  decoded.id = id;
  decoded.extended = extended;
  decoded.remote = remote;
  decoded.dlc = static_cast<std::uint8_t>(dlc);
  if (!parseHexBytes(line + 2 + id_digits, data_digits / 2, decoded.data.data())) {
    return SlcanLine::kMalformed;
  }
  std::uint32_t stamp = 0;
  if (length == frame_length + 4 && !parseHex(line + frame_length, 4, stamp)) {
    return SlcanLine::kMalformed;
  }
  frame = decoded;
  return SlcanLine::kFrame;
}

}  // namespace uvms::drivers
