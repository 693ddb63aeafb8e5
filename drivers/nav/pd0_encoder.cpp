#include "drivers/nav/pd0_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace uvms::drivers {

namespace {

constexpr std::size_t kHeaderFixed = 6;  // sync x2, length, spare, type count
constexpr std::size_t kFixedSize = 59;
constexpr std::size_t kVariableSize = 65;
constexpr std::size_t kBottomSize = 85;
constexpr std::uint8_t kCentury = 20;  // the Y2K clock's century byte
constexpr std::int16_t kBadVelocity = -32768;

void putU16(std::uint8_t* p, std::uint32_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>((v >> 8) & 0xFF);
}

void putU32(std::uint8_t* p, std::uint32_t v) noexcept {
  putU16(p, v & 0xFFFF);
  putU16(p + 2, v >> 16);
}

// `value / unit` rounded and saturated to [lo, hi].
long scaled(double value, double unit, long lo, long hi) noexcept {
  const double x = std::round(value / unit);
  if (!(x > static_cast<double>(lo)))
    return lo;
  return x < static_cast<double>(hi) ? static_cast<long>(x) : hi;
}

std::size_t profileSize(const Pd0Ensemble& e) noexcept {
  return 2 + 2 * static_cast<std::size_t>(e.fixed.beams) * e.fixed.cells;
}

std::size_t typeCount(const Pd0Ensemble& e, bool velocity_profile) noexcept {
  return (e.has_fixed ? 1 : 0) + (e.has_variable ? 1 : 0) + (velocity_profile ? 1 : 0) +
         (e.has_bottom ? 1 : 0);
}

void writeFixed(const Pd0FixedLeader& f, std::uint8_t* p) noexcept {
  putU16(p, 0x0000);
  p[2] = f.firmware_version;
  p[3] = f.firmware_revision;
  putU16(p + 4, f.system_configuration);
  p[8] = f.beams;
  p[9] = f.cells;
  p[25] = f.coordinate_transform;
  p[58] = static_cast<std::uint8_t>(scaled(f.beam_angle_deg, 1.0, 0, 255));
}

void writeVariable(const Pd0VariableLeader& v, std::uint8_t* p) noexcept {
  putU16(p, 0x0080);
  putU16(p + 2, v.ensemble_number & 0xFFFF);
  std::copy(v.rtc.begin(), v.rtc.end(), p + 4);
  p[11] = static_cast<std::uint8_t>((v.ensemble_number >> 16) & 0xFF);
  putU16(p + 14, static_cast<std::uint32_t>(scaled(v.sound_speed, 1.0, 0, 65535)));
  putU16(p + 16, static_cast<std::uint32_t>(scaled(v.depth, 0.1, 0, 65535)));
  putU16(p + 18, static_cast<std::uint32_t>(scaled(v.heading_deg, 0.01, 0, 35999)));
  putU16(p + 20, static_cast<std::uint32_t>(scaled(v.pitch_deg, 0.01, -32767, 32767)));
  putU16(p + 22, static_cast<std::uint32_t>(scaled(v.roll_deg, 0.01, -32767, 32767)));
  putU16(p + 26, static_cast<std::uint32_t>(scaled(v.temperature_c, 0.01, -32767, 32767)));
  if (v.has_pressure)
    putU32(p + 48, static_cast<std::uint32_t>(scaled(v.pressure_pa, 10.0, 0, 0x7FFFFFFF)));
  p[57] = kCentury;
  std::copy(v.rtc.begin(), v.rtc.end(), p + 58);
}

void writeProfile(const Pd0Ensemble& e, std::uint8_t* p) noexcept {
  putU16(p, 0x0100);
  for (std::size_t i = 2; i < profileSize(e); i += 2)
    putU16(p + i, static_cast<std::uint16_t>(kBadVelocity));
}

void writeBottom(const Pd0BottomTrack& b, std::uint8_t* p) noexcept {
  putU16(p, 0x0600);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto cm = static_cast<std::uint32_t>(scaled(b.range[i], 0.01, 0, 0xFFFFFF));
    putU16(p + 16 + 2 * i, cm & 0xFFFF);
    p[77 + i] = static_cast<std::uint8_t>(cm >> 16);
    const long mm_s = b.valid[i] ? scaled(b.velocity[i], 0.001, -32767, 32767) : kBadVelocity;
    putU16(p + 24 + 2 * i, static_cast<std::uint16_t>(mm_s));
    p[32 + i] = b.correlation[i];
    p[36 + i] = b.amplitude[i];
    p[40 + i] = b.percent_good[i];
  }
}

}  // namespace

std::size_t pd0EncodedSize(const Pd0Ensemble& e, bool velocity_profile) noexcept {
  return kHeaderFixed + 2 * typeCount(e, velocity_profile) + (e.has_fixed ? kFixedSize : 0) +
         (e.has_variable ? kVariableSize : 0) + (velocity_profile ? profileSize(e) : 0) +
         (e.has_bottom ? kBottomSize : 0) + 2;
}

std::size_t encodePd0(const Pd0Ensemble& e, bool velocity_profile, std::uint8_t* out,
                      std::size_t capacity) noexcept {
  const std::size_t size = pd0EncodedSize(e, velocity_profile);
  if (size > capacity || size - 2 > 0xFFFF)
    return 0;
  std::memset(out, 0, size);
  out[0] = out[1] = 0x7F;
  putU16(out + 2, static_cast<std::uint32_t>(size - 2));
  std::size_t types = 0;
  std::size_t at = kHeaderFixed + 2 * typeCount(e, velocity_profile);
  const auto begin = [&](std::size_t type_size) {
    putU16(out + kHeaderFixed + 2 * types++, static_cast<std::uint32_t>(at));
    std::uint8_t* p = out + at;
    at += type_size;
    return p;
  };
  if (e.has_fixed)
    writeFixed(e.fixed, begin(kFixedSize));
  if (e.has_variable)
    writeVariable(e.variable, begin(kVariableSize));
  if (velocity_profile)
    writeProfile(e, begin(profileSize(e)));
  if (e.has_bottom)
    writeBottom(e.bottom, begin(kBottomSize));
  out[5] = static_cast<std::uint8_t>(types);
  std::uint16_t sum = 0;
  for (std::size_t i = 0; i + 2 < size; ++i)
    sum = static_cast<std::uint16_t>(sum + out[i]);
  putU16(out + size - 2, sum);
  return size;
}

}  // namespace uvms::drivers
