#include "drivers/nav/pd0.hpp"

#include <algorithm>
#include <cstring>

namespace uvms::drivers {

namespace {

constexpr std::uint8_t kSync = 0x7F;
constexpr std::uint16_t kFixedLeaderId = 0x0000;
constexpr std::uint16_t kVariableLeaderId = 0x0080;
constexpr std::uint16_t kBottomTrackId = 0x0600;
constexpr std::size_t kHeaderFixed = 6;  // sync x2, length, spare, type count

// Shortest spans of the fields we read (offsets in pd0.hpp).
constexpr std::size_t kFixedMin = 42;
constexpr std::size_t kFixedBeamAngle = 59;
constexpr std::size_t kVariableMin = 42;
constexpr std::size_t kVariablePressure = 56;
constexpr std::size_t kBottomMin = 44;
constexpr std::size_t kBottomRangeMsb = 81;

std::uint16_t u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::int16_t i16(const std::uint8_t* p) noexcept {
  return static_cast<std::int16_t>(u16(p));
}
std::uint32_t u32(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

void decodeFixed(const std::uint8_t* p, std::size_t span, Pd0FixedLeader& f) noexcept {
  f.firmware_version = p[2];
  f.firmware_revision = p[3];
  f.system_configuration = u16(p + 4);
  f.beams = p[8];
  f.cells = p[9];
  f.coordinate_transform = p[25];
  static constexpr std::array<double, 4> kAngles{15.0, 20.0, 30.0, 0.0};
  f.beam_angle_deg = kAngles[p[5] & 3];
  if (span >= kFixedBeamAngle && p[58] != 0)
    f.beam_angle_deg = p[58];
}

void decodeVariable(const std::uint8_t* p, std::size_t span, Pd0VariableLeader& v) noexcept {
  v.ensemble_number = u16(p + 2) + (static_cast<std::uint32_t>(p[11]) << 16);
  std::copy(p + 4, p + 11, v.rtc.begin());
  v.sound_speed = u16(p + 14);
  v.depth = 0.1 * u16(p + 16);
  v.heading_deg = 0.01 * u16(p + 18);
  v.pitch_deg = 0.01 * i16(p + 20);
  v.roll_deg = 0.01 * i16(p + 22);
  v.temperature_c = 0.01 * i16(p + 26);
  v.has_pressure = span >= kVariablePressure;
  v.pressure_pa = v.has_pressure ? 10.0 * u32(p + 48) : 0.0;
}

void decodeBottom(const std::uint8_t* p, std::size_t span, Pd0BottomTrack& b) noexcept {
  for (std::size_t i = 0; i < 4; ++i) {
    std::uint32_t cm = u16(p + 16 + 2 * i);
    if (span >= kBottomRangeMsb)
      cm += static_cast<std::uint32_t>(p[77 + i]) << 16;
    b.range[i] = 0.01 * cm;
    const std::int16_t mm_s = i16(p + 24 + 2 * i);
    b.valid[i] = mm_s != -32768;
    b.velocity[i] = b.valid[i] ? 0.001 * mm_s : 0.0;
    b.correlation[i] = p[32 + i];
    b.amplitude[i] = p[36 + i];
    b.percent_good[i] = p[40 + i];
  }
}

}  // namespace

bool decodePd0(const std::uint8_t* data, std::size_t size, Pd0Ensemble& out,
               Pd0Reject& reason) noexcept {
  if (size < kHeaderFixed + 2 || data[0] != kSync || data[1] != kSync) {
    reason = Pd0Reject::kBadLength;
    return false;
  }
  const std::size_t length = u16(data + 2);
  if (length + 2 != size || length < kHeaderFixed) {
    reason = Pd0Reject::kBadLength;
    return false;
  }
  std::uint16_t sum = 0;
  for (std::size_t i = 0; i < length; ++i)
    sum = static_cast<std::uint16_t>(sum + data[i]);
  if (sum != u16(data + length)) {
    reason = Pd0Reject::kBadChecksum;
    return false;
  }
  const std::size_t types = data[5];
  const std::size_t first = kHeaderFixed + 2 * types;
  if (first > length) {
    reason = Pd0Reject::kBadOffsets;
    return false;
  }
  out = Pd0Ensemble{};
  for (std::size_t t = 0; t < types; ++t) {
    const std::size_t offset = u16(data + kHeaderFixed + 2 * t);
    const std::size_t end = t + 1 < types ? u16(data + kHeaderFixed + 2 * (t + 1)) : length;
    if (offset < first || end > length || end < offset + 2) {
      reason = Pd0Reject::kBadOffsets;
      return false;
    }
    const std::uint8_t* p = data + offset;
    const std::size_t span = end - offset;
    switch (u16(p)) {
      case kFixedLeaderId:
        if (span < kFixedMin)
          break;
        decodeFixed(p, span, out.fixed);
        out.has_fixed = true;
        continue;
      case kVariableLeaderId:
        if (span < kVariableMin)
          break;
        decodeVariable(p, span, out.variable);
        out.has_variable = true;
        continue;
      case kBottomTrackId:
        if (span < kBottomMin)
          break;
        decodeBottom(p, span, out.bottom);
        out.has_bottom = true;
        continue;
      default:
        ++out.skipped_types;
        continue;
    }
    reason = Pd0Reject::kTruncatedType;
    return false;
  }
  return true;
}

std::size_t Pd0Framer::feed(const std::uint8_t* data, std::size_t size) noexcept {
  const std::size_t take = std::min(size, kCapacity - length_);
  std::memcpy(buffer_.data() + length_, data, take);
  length_ += take;
  return take;
}

void Pd0Framer::dropTo(std::size_t index) noexcept {
  index = std::min(index, length_);
  std::memmove(buffer_.data(), buffer_.data() + index, length_ - index);
  length_ -= index;
}

void Pd0Framer::resynchronize() noexcept {
  // Skip the current start and everything up to the next 0x7F 0x7F (or a
  // trailing 0x7F that may begin one).
  std::size_t i = 1;
  while (i < length_ && !(buffer_[i] == kSync && (i + 1 == length_ || buffer_[i + 1] == kSync))) {
    ++i;
  }
  rejects_[static_cast<int>(Pd0Reject::kGarbageBytes)] += i;
  dropTo(i);
}

bool Pd0Framer::next(Pd0Ensemble& out) noexcept {
  for (;;) {
    if (length_ == 0)
      return false;
    if (buffer_[0] != kSync || (length_ >= 2 && buffer_[1] != kSync)) {
      resynchronize();
      continue;
    }
    if (length_ < 4)
      return false;
    const std::size_t total = static_cast<std::size_t>(u16(buffer_.data() + 2)) + 2;
    if (total < kHeaderFixed + 2 || total > kCapacity) {
      ++rejects_[static_cast<int>(Pd0Reject::kBadLength)];
      resynchronize();
      continue;
    }
    if (length_ < total)
      return false;
    Pd0Reject reason = Pd0Reject::kBadLength;
    if (decodePd0(buffer_.data(), total, out, reason)) {
      dropTo(total);
      ++ensembles_;
      return true;
    }
    ++rejects_[static_cast<int>(reason)];
    resynchronize();
  }
}

}  // namespace uvms::drivers
