#pragma once

// Test-only PD0 ensemble writer, laid out from the offsets documented in
// drivers/nav/pd0.hpp (not from our decoder): header, fixed leader (59
// bytes, firmware 51.x layout), variable leader (65 bytes), bottom track
// (85 bytes) and optionally an extra data type the decoder must skip.

#include <array>
#include <cstdint>
#include <vector>

namespace uvms::drivers::testing {

struct Pd0Fields {
  std::uint8_t coordinate_transform = 0x0F;  // EX 01111: instrument, tilts, 3-beam, bin map
  std::uint8_t beam_angle = 25;
  std::uint16_t ensemble = 42;
  std::int16_t pitch = -123;  // 0.01 deg
  std::int16_t roll = 456;    // 0.01 deg
  std::uint16_t heading = 27407;
  std::uint32_t pressure_dapa = 12345;
  std::array<std::uint32_t, 4> range_cm{1234, 1240, 1250, 70000};
  std::array<std::int16_t, 4> velocity_mm_s{512, -256, 10, -3};
  bool extra_type = false;  // a 0x0100 velocity profile of 2 cells
};

inline void putU16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

inline std::vector<std::uint8_t> writePd0(const Pd0Fields& f) {
  const std::size_t types = f.extra_type ? 4 : 3;
  const std::size_t header = 6 + 2 * types;
  const std::size_t fixed = header, variable = fixed + 59, extra = variable + 65;
  const std::size_t bottom = extra + (f.extra_type ? 2 + 2 * 4 * 2 : 0);
  const std::size_t length = bottom + 85;
  std::vector<std::uint8_t> b(length + 2, 0);
  b[0] = b[1] = 0x7F;
  putU16(b, 2, static_cast<std::uint16_t>(length));
  b[5] = static_cast<std::uint8_t>(types);
  putU16(b, 6, static_cast<std::uint16_t>(fixed));
  putU16(b, 8, static_cast<std::uint16_t>(variable));
  if (f.extra_type) {
    putU16(b, 10, static_cast<std::uint16_t>(extra));
    putU16(b, 12, static_cast<std::uint16_t>(bottom));
  } else {
    putU16(b, 10, static_cast<std::uint16_t>(bottom));
  }
  // Fixed leader, ID 0x0000.
  b[fixed + 2] = 51;
  b[fixed + 3] = 40;
  b[fixed + 4] = 0xCB;
  b[fixed + 5] = 0x43;  // beam-angle bits 11: "other", byte 58 holds it
  b[fixed + 8] = 4;
  b[fixed + 9] = 2;
  b[fixed + 25] = f.coordinate_transform;
  b[fixed + 58] = f.beam_angle;
  // Variable leader, ID 0x0080.
  putU16(b, variable, 0x0080);
  putU16(b, variable + 2, f.ensemble);
  const std::array<std::uint8_t, 7> rtc{26, 12, 17, 9, 30, 15, 25};
  for (std::size_t i = 0; i < 7; ++i)
    b[variable + 4 + i] = rtc[i];
  putU16(b, variable + 14, 1500);
  putU16(b, variable + 16, 123);
  putU16(b, variable + 18, f.heading);
  putU16(b, variable + 20, static_cast<std::uint16_t>(f.pitch));
  putU16(b, variable + 22, static_cast<std::uint16_t>(f.roll));
  putU16(b, variable + 26, 1234);
  putU16(b, variable + 48, static_cast<std::uint16_t>(f.pressure_dapa & 0xFFFF));
  putU16(b, variable + 50, static_cast<std::uint16_t>(f.pressure_dapa >> 16));
  if (f.extra_type)
    putU16(b, extra, 0x0100);
  // Bottom track, ID 0x0600.
  putU16(b, bottom, 0x0600);
  for (std::size_t i = 0; i < 4; ++i) {
    putU16(b, bottom + 16 + 2 * i, static_cast<std::uint16_t>(f.range_cm[i] & 0xFFFF));
    putU16(b, bottom + 24 + 2 * i, static_cast<std::uint16_t>(f.velocity_mm_s[i]));
    b[bottom + 32 + i] = 200;
    b[bottom + 36 + i] = 100;
    b[bottom + 40 + i] = 99;
    b[bottom + 77 + i] = static_cast<std::uint8_t>(f.range_cm[i] >> 16);
  }
  std::uint16_t sum = 0;
  for (std::size_t i = 0; i < length; ++i)
    sum = static_cast<std::uint16_t>(sum + b[i]);
  putU16(b, length, sum);
  return b;
}

}  // namespace uvms::drivers::testing
