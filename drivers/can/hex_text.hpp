#pragma once

// Hexadecimal text of CAN identifiers and data bytes, shared by the text
// formats of frames: slcan lines (slcan_codec.hpp) and candump logs
// (candump_log.hpp), and by navigation recordings (drivers/nav/
// nav_recording.hpp). All write upper case and read either case.

#include <cstddef>
#include <cstdint>

namespace uvms::drivers {

/// Writes the low `digits` hex digits of `value`, most significant first, at
/// `out`; returns the position after the last one.
char* writeHex(std::uint32_t value, std::size_t digits, char* out) noexcept;

/// Writes `size` bytes as two hex digits each; returns the position after them.
char* writeHexBytes(const std::uint8_t* bytes, std::size_t size, char* out) noexcept;

/// Reads exactly `digits` hex digits at `text` into `value`; false if any of
/// them is not a hex digit.
[[nodiscard]] bool parseHex(const char* text, std::size_t digits, std::uint32_t& value) noexcept;

/// Reads `size` bytes of two hex digits each; false on a non-digit.
[[nodiscard]] bool parseHexBytes(const char* text, std::size_t size, std::uint8_t* bytes) noexcept;

}  // namespace uvms::drivers
