#include "drivers/nav/nmea_messages.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace uvms::drivers {

bool nmeaNumber(std::string_view field, double& out) noexcept {
  if (field.empty())
    return false;
  if (field.front() == '+')
    field.remove_prefix(1);
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
  return ec == std::errc() && end == field.data() + field.size() && std::isfinite(out);
}

namespace {

bool integer(std::string_view field, int& out) noexcept {
  if (field.empty())
    return false;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), out);
  return ec == std::errc() && end == field.data() + field.size();
}

// An optional number: empty fields read as `fallback`.
bool optionalNumber(std::string_view field, double fallback, double& out) noexcept {
  if (field.empty()) {
    out = fallback;
    return true;
  }
  return nmeaNumber(field, out);
}

// hhmmss[.sss] to seconds since midnight.
bool utc(std::string_view field, double& out) noexcept {
  double v = 0.0;
  if (field.size() < 6 || !nmeaNumber(field, v) || v < 0.0)
    return false;
  const double hh = std::floor(v / 10000.0);
  const double mm = std::floor((v - hh * 10000.0) / 100.0);
  const double ss = v - hh * 10000.0 - mm * 100.0;
  if (hh > 23.0 || mm > 59.0 || ss >= 61.0)
    return false;
  out = hh * 3600.0 + mm * 60.0 + ss;
  return true;
}

// (d)ddmm.mmmm plus hemisphere to signed degrees.
bool coordinate(std::string_view value, std::string_view hemisphere, char positive, char negative,
                double limit, double& out) noexcept {
  double v = 0.0;
  if (!nmeaNumber(value, v) || v < 0.0 || hemisphere.size() != 1)
    return false;
  const double degrees = std::floor(v / 100.0);
  const double minutes = v - degrees * 100.0;
  if (minutes >= 60.0)
    return false;
  out = degrees + minutes / 60.0;
  if (out > limit)
    return false;
  if (hemisphere[0] == negative) {
    out = -out;
  } else if (hemisphere[0] != positive) {
    return false;
  }
  return true;
}

// Latitude and longitude from the four fields starting at `at`.
bool position(const NmeaSentence& s, std::size_t at, double& latitude, double& longitude) noexcept {
  const auto& f = s.fields;
  return coordinate(f[at], f[at + 1], 'N', 'S', 90.0, latitude) &&
         coordinate(f[at + 2], f[at + 3], 'E', 'W', 180.0, longitude);
}

// Roll, pitch and heading within their ranges (decoders of every attitude
// sentence share it).
NmeaDecode checkedAttitude(const NmeaAttitude& a) noexcept {
  const bool ok = std::abs(a.roll_deg) <= 180.0 && std::abs(a.pitch_deg) <= 90.0 &&
                  a.heading_deg >= 0.0 && a.heading_deg <= 360.0;
  return ok ? NmeaDecode::kOk : NmeaDecode::kMalformed;
}

bool field(const NmeaSentence& s, std::size_t i, std::string_view& out) noexcept {
  if (i >= s.field_count)
    return false;
  out = s.fields[i];
  return true;
}

bool endsWith(std::string_view s, std::string_view suffix) noexcept {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// ddmm.mmmmmm / dddmm.mmmmmm and the hemisphere letter.
struct Sexagesimal {
  int degrees;
  double minutes;
  char hemisphere;
};
Sexagesimal sexagesimal(double deg, char positive, char negative) noexcept {
  const double a = std::abs(deg);
  int d = static_cast<int>(std::floor(a));
  double m = std::round((a - d) * 60.0 * 1e6) / 1e6;
  if (m >= 60.0) {
    ++d;
    m -= 60.0;
  }
  return {d, m, deg < 0.0 ? negative : positive};
}

struct Clock {
  int hh, mm;
  double ss;
};
Clock clockOf(double utc_seconds) noexcept {
  const double t = std::fmod(std::max(utc_seconds, 0.0), 86400.0);
  const int hh = static_cast<int>(t / 3600.0);
  const int mm = static_cast<int>((t - hh * 3600.0) / 60.0);
  return {hh, mm, t - hh * 3600.0 - mm * 60.0};
}

}  // namespace

NmeaKind nmeaKind(const NmeaSentence& s) noexcept {
  if (s.address == "VNYMR" || (s.address == "VNRRG" && s.field_count > 0 && s.fields[0] == "27"))
    return NmeaKind::kVnymr;
  if (s.address == "PASHR")
    return NmeaKind::kPashr;
  if (s.address == "PRDID")
    return NmeaKind::kPrdid;
  if (s.address == "PSXN" && s.field_count > 0) {
    if (s.fields[0] == "23")
      return NmeaKind::kPsxn23;
    if (s.fields[0] == "24")
      return NmeaKind::kPsxn24;
    return NmeaKind::kUnknown;
  }
  if (s.address.size() != 5 || s.address[0] == 'P')
    return NmeaKind::kUnknown;
  if (endsWith(s.address, "HDT"))
    return NmeaKind::kHdt;
  if (endsWith(s.address, "GGA"))
    return NmeaKind::kGga;
  if (endsWith(s.address, "RMC"))
    return NmeaKind::kRmc;
  if (endsWith(s.address, "DPT"))
    return NmeaKind::kDpt;
  if (endsWith(s.address, "XDR"))
    return NmeaKind::kXdr;
  return NmeaKind::kUnknown;
}

NmeaDecode decodeHdt(const NmeaSentence& s, NmeaHeading& out) noexcept {
  std::string_view h, t;
  if (!field(s, 0, h) || !field(s, 1, t) || t != "T")
    return NmeaDecode::kMalformed;
  if (!nmeaNumber(h, out.heading_deg) || out.heading_deg < 0.0 || out.heading_deg > 360.0) {
    return NmeaDecode::kMalformed;
  }
  return NmeaDecode::kOk;
}

NmeaDecode decodeGga(const NmeaSentence& s, NmeaGga& out) noexcept {
  if (s.field_count < 14)
    return NmeaDecode::kMalformed;
  const auto& f = s.fields;
  if (!integer(f[5], out.quality) || out.quality < 0 || out.quality > 9) {
    return NmeaDecode::kMalformed;
  }
  if (out.quality == 0)
    return NmeaDecode::kNoFix;
  if (!utc(f[0], out.utc_seconds) || !position(s, 1, out.latitude_deg, out.longitude_deg) ||
      !integer(f[6], out.satellites) || !optionalNumber(f[7], 0.0, out.hdop) ||
      !optionalNumber(f[8], 0.0, out.altitude)) {
    return NmeaDecode::kMalformed;
  }
  return NmeaDecode::kOk;
}

NmeaDecode decodeRmc(const NmeaSentence& s, NmeaRmc& out) noexcept {
  if (s.field_count < 11)
    return NmeaDecode::kMalformed;
  const auto& f = s.fields;
  if (f[1] == "V")
    return NmeaDecode::kNoFix;
  if (f[1] != "A" || !utc(f[0], out.utc_seconds) ||
      !position(s, 2, out.latitude_deg, out.longitude_deg) ||
      !optionalNumber(f[6], 0.0, out.speed_knots) || !optionalNumber(f[7], 0.0, out.course_deg)) {
    return NmeaDecode::kMalformed;
  }
  return NmeaDecode::kOk;
}

NmeaDecode decodeDpt(const NmeaSentence& s, NmeaDepth& out) noexcept {
  std::string_view d, o;
  if (!field(s, 0, d) || !nmeaNumber(d, out.depth))
    return NmeaDecode::kMalformed;
  if (!field(s, 1, o))
    o = {};
  if (!optionalNumber(o, 0.0, out.offset))
    return NmeaDecode::kMalformed;
  return NmeaDecode::kOk;
}

NmeaDecode decodeXdrPressure(const NmeaSentence& s, NmeaPressure& out) noexcept {
  // Up to eight (type, value, unit, id) quadruples; the first pressure wins.
  for (std::size_t i = 0; i + 3 < s.field_count + 1 && i + 2 < s.field_count; i += 4) {
    if (s.fields[i] != "P")
      continue;
    double v = 0.0;
    if (!nmeaNumber(s.fields[i + 1], v))
      return NmeaDecode::kMalformed;
    if (s.fields[i + 2] == "B") {
      out.pascal = v * 1e5;
    } else if (s.fields[i + 2] == "P") {
      out.pascal = v;
    } else {
      return NmeaDecode::kMalformed;
    }
    return out.pascal >= 0.0 ? NmeaDecode::kOk : NmeaDecode::kMalformed;
  }
  return NmeaDecode::kMalformed;
}

NmeaDecode decodePashr(const NmeaSentence& s, NmeaAttitude& out) noexcept {
  if (s.field_count < 6)
    return NmeaDecode::kMalformed;
  const auto& f = s.fields;
  double t = 0.0;
  if (!utc(f[0], t) || !nmeaNumber(f[1], out.heading_deg) || f[2] != "T" ||
      !nmeaNumber(f[3], out.roll_deg) || !nmeaNumber(f[4], out.pitch_deg) ||
      !optionalNumber(f[5], 0.0, out.heave)) {
    return NmeaDecode::kMalformed;
  }
  out.roll_sd = out.pitch_sd = out.heading_sd = 0.0;
  if (s.field_count >= 9 &&
      (!optionalNumber(f[6], 0.0, out.roll_sd) || !optionalNumber(f[7], 0.0, out.pitch_sd) ||
       !optionalNumber(f[8], 0.0, out.heading_sd))) {
    return NmeaDecode::kMalformed;
  }
  return checkedAttitude(out);
}

NmeaDecode decodePrdid(const NmeaSentence& s, NmeaAttitude& out) noexcept {
  if (s.field_count < 3 || !nmeaNumber(s.fields[0], out.pitch_deg) ||
      !nmeaNumber(s.fields[1], out.roll_deg) || !nmeaNumber(s.fields[2], out.heading_deg)) {
    return NmeaDecode::kMalformed;
  }
  out.heave = out.roll_sd = out.pitch_sd = out.heading_sd = 0.0;
  return checkedAttitude(out);
}

NmeaDecode decodePsxn23(const NmeaSentence& s, NmeaAttitude& out) noexcept {
  if (s.field_count < 5 || s.fields[0] != "23" || !nmeaNumber(s.fields[1], out.roll_deg) ||
      !nmeaNumber(s.fields[2], out.pitch_deg) || !nmeaNumber(s.fields[3], out.heading_deg) ||
      !optionalNumber(s.fields[4], 0.0, out.heave)) {
    return NmeaDecode::kMalformed;
  }
  out.roll_sd = out.pitch_sd = out.heading_sd = 0.0;
  return checkedAttitude(out);
}

NmeaDecode decodePsxn24(const NmeaSentence& s, NmeaRates& out) noexcept {
  if (s.field_count < 5 || s.fields[0] != "24" || !nmeaNumber(s.fields[1], out.roll_rate_deg_s) ||
      !nmeaNumber(s.fields[2], out.pitch_rate_deg_s) ||
      !nmeaNumber(s.fields[3], out.yaw_rate_deg_s) ||
      !nmeaNumber(s.fields[4], out.vertical_velocity)) {
    return NmeaDecode::kMalformed;
  }
  return NmeaDecode::kOk;
}

NmeaDecode decodeVnymr(const NmeaSentence& s, NmeaVnymr& out) noexcept {
  // A register read answers with the register number first.
  const std::size_t first = s.address == "VNRRG" ? 1 : 0;
  if (nmeaKind(s) != NmeaKind::kVnymr || s.field_count != first + 12)
    return NmeaDecode::kMalformed;
  const auto* f = s.fields.data() + first;
  if (!nmeaNumber(f[0], out.yaw_deg) || !nmeaNumber(f[1], out.pitch_deg) ||
      !nmeaNumber(f[2], out.roll_deg))
    return NmeaDecode::kMalformed;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!nmeaNumber(f[3 + i], out.magnetic[i]) || !nmeaNumber(f[6 + i], out.acceleration[i]) ||
        !nmeaNumber(f[9 + i], out.angular_rate[i])) {
      return NmeaDecode::kMalformed;
    }
  }
  const bool ok = std::abs(out.yaw_deg) <= 360.0 && std::abs(out.pitch_deg) <= 90.0 &&
                  std::abs(out.roll_deg) <= 180.0;
  return ok ? NmeaDecode::kOk : NmeaDecode::kMalformed;
}

NmeaDecode decodeAttitude(const NmeaSentence& s, NmeaAttitude& out) noexcept {
  switch (nmeaKind(s)) {
    case NmeaKind::kPashr:
      return decodePashr(s, out);
    case NmeaKind::kPrdid:
      return decodePrdid(s, out);
    case NmeaKind::kPsxn23:
      return decodePsxn23(s, out);
    default:
      return NmeaDecode::kMalformed;
  }
}

std::size_t encodeHdt(char* b, std::size_t n, std::string_view talker,
                      const NmeaHeading& m) noexcept {
  return finishNmeaSentence(b, n,
                            std::snprintf(b, n, "$%.2sHDT,%.2f,T", talker.data(), m.heading_deg));
}

std::size_t encodeGga(char* b, std::size_t n, std::string_view talker, const NmeaGga& m) noexcept {
  const Clock c = clockOf(m.utc_seconds);
  if (m.quality == 0) {
    return finishNmeaSentence(b, n,
                              std::snprintf(b, n, "$%.2sGGA,%02d%02d%06.3f,,,,,0,%02d,,,,,,,",
                                            talker.data(), c.hh, c.mm, c.ss, m.satellites));
  }
  const Sexagesimal lat = sexagesimal(m.latitude_deg, 'N', 'S');
  const Sexagesimal lon = sexagesimal(m.longitude_deg, 'E', 'W');
  return finishNmeaSentence(
      b, n,
      std::snprintf(
          b, n, "$%.2sGGA,%02d%02d%06.3f,%02d%09.6f,%c,%03d%09.6f,%c,%d,%02d,%.1f,%.2f,M,,M,,",
          talker.data(), c.hh, c.mm, c.ss, lat.degrees, lat.minutes, lat.hemisphere, lon.degrees,
          lon.minutes, lon.hemisphere, m.quality, m.satellites, m.hdop, m.altitude));
}

std::size_t encodeRmc(char* b, std::size_t n, std::string_view talker, const NmeaRmc& m) noexcept {
  const Clock c = clockOf(m.utc_seconds);
  const Sexagesimal lat = sexagesimal(m.latitude_deg, 'N', 'S');
  const Sexagesimal lon = sexagesimal(m.longitude_deg, 'E', 'W');
  return finishNmeaSentence(
      b, n,
      std::snprintf(b, n,
                    "$%.2sRMC,%02d%02d%06.3f,A,%02d%09.6f,%c,%03d%09.6f,%c,%.3f,%.2f,010100,,,A",
                    talker.data(), c.hh, c.mm, c.ss, lat.degrees, lat.minutes, lat.hemisphere,
                    lon.degrees, lon.minutes, lon.hemisphere, m.speed_knots, m.course_deg));
}

std::size_t encodeDpt(char* b, std::size_t n, std::string_view talker,
                      const NmeaDepth& m) noexcept {
  return finishNmeaSentence(
      b, n, std::snprintf(b, n, "$%.2sDPT,%.3f,%.3f", talker.data(), m.depth, m.offset));
}

std::size_t encodeXdrPressure(char* b, std::size_t n, std::string_view talker,
                              const NmeaPressure& m) noexcept {
  return finishNmeaSentence(
      b, n, std::snprintf(b, n, "$%.2sXDR,P,%.6f,B,PRESS", talker.data(), m.pascal * 1e-5));
}

std::size_t encodePashr(char* b, std::size_t n, double utc_seconds,
                        const NmeaAttitude& m) noexcept {
  const Clock c = clockOf(utc_seconds);
  return finishNmeaSentence(
      b, n,
      std::snprintf(b, n, "$PASHR,%02d%02d%06.3f,%.3f,T,%+.3f,%+.3f,%+.3f,%.3f,%.3f,%.3f,1,1", c.hh,
                    c.mm, c.ss, m.heading_deg, m.roll_deg, m.pitch_deg, m.heave, m.roll_sd,
                    m.pitch_sd, m.heading_sd));
}

std::size_t encodePrdid(char* b, std::size_t n, const NmeaAttitude& m) noexcept {
  return finishNmeaSentence(
      b, n, std::snprintf(b, n, "$PRDID,%+.2f,%+.2f,%.2f", m.pitch_deg, m.roll_deg, m.heading_deg));
}

std::size_t encodeVnymr(char* b, std::size_t n, const NmeaVnymr& m) noexcept {
  const double yaw = std::remainder(m.yaw_deg, 360.0);
  const auto& g = m.magnetic;
  const auto& a = m.acceleration;
  const auto& w = m.angular_rate;
  return finishNmeaSentence(
      b, n,
      std::snprintf(b, n,
                    "$VNYMR,%+08.3f,%+08.3f,%+08.3f,%+08.4f,%+08.4f,%+08.4f,%+07.3f,%+07.3f,"
                    "%+07.3f,%+010.6f,%+010.6f,%+010.6f",
                    yaw, m.pitch_deg, m.roll_deg, g[0], g[1], g[2], a[0], a[1], a[2], w[0], w[1],
                    w[2]));
}

}  // namespace uvms::drivers
