#include "drivers/nav/nav_sample_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/pd0_encoder.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace uvms::drivers {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::uint8_t kCoordinatesInstrument = 0x0F;  // EX 01111
// WorkHorse firmware 51.40, 600 kHz, convex, down-looking; beam-angle bits
// 01 (20 deg): dolfyn refuses 11 ("other"), and byte 58 gives the angle.
constexpr std::uint16_t kSystemConfiguration = 0x41CB;

// Heading [deg] in [0, 360) of a direction [rad] clockwise from north.
double headingDeg(double radians) noexcept {
  const double h = std::fmod(radians * kDeg, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

// Roll, pitch, heading [deg] of a sensor-to-NED attitude, the inverse of
// attitudeFromNmea (both the z-y-x composition of rotationFromRpy).
NmeaAttitude nmeaAttitude(const Eigen::Quaterniond& q) noexcept {
  const Eigen::Vector3d rpy = navigation::rpyFromRotation(q.toRotationMatrix());
  NmeaAttitude a;
  a.roll_deg = rpy.x() * kDeg;
  a.pitch_deg = rpy.y() * kDeg;
  a.heading_deg = headingDeg(rpy.z());
  return a;
}

// The ensemble clock (yy mm dd hh mm ss hundredths): the wire time's time
// of day on 1 January 2024.
std::array<std::uint8_t, 7> ensembleClock(double wire_time) noexcept {
  const double day = std::fmod(std::max(wire_time, 0.0), 86400.0);
  const auto hundredths = static_cast<long>(day * 100.0);
  return {24,
          1,
          1,
          static_cast<std::uint8_t>(hundredths / 360000),
          static_cast<std::uint8_t>(hundredths / 6000 % 60),
          static_cast<std::uint8_t>(hundredths / 100 % 60),
          static_cast<std::uint8_t>(hundredths % 100)};
}

// A DVL sample as ensemble number `ensemble`, its beams at `beam_angle` [deg].
Pd0Ensemble dvlEnsemble(double wire_time, const navigation::DvlSample& s, double beam_angle,
                        std::uint32_t ensemble) noexcept {
  Pd0Ensemble e;
  e.has_fixed = e.has_variable = e.has_bottom = true;
  e.fixed.firmware_version = 51;
  e.fixed.firmware_revision = 40;
  e.fixed.system_configuration = kSystemConfiguration;
  e.fixed.beams = 4;
  e.fixed.cells = 1;
  e.fixed.coordinate_transform = kCoordinatesInstrument;
  e.fixed.beam_angle_deg = beam_angle;
  e.variable.ensemble_number = ensemble;
  e.variable.rtc = ensembleClock(wire_time);
  e.variable.sound_speed = 1500.0;
  Pd0BottomTrack& b = e.bottom;
  const double range = s.bottom_lock ? std::max(s.altitude, 0.01) : 0.0;
  for (int i = 0; i < 4; ++i) {
    b.range[i] = range;
    b.valid[i] = s.bottom_lock;
    b.velocity[i] = i < 3 ? s.velocity[i] : 0.0;  // the error velocity: 0
    b.correlation[i] = s.bottom_lock ? 200 : 0;
    b.amplitude[i] = s.bottom_lock ? 100 : 0;
    b.percent_good[i] = s.bottom_lock ? 100 : 0;
  }
  return e;
}

// A fix through the tangent plane at the GPS origin, its one-sigma as HDOP x
// `fix_stddev`; a sample without a fix as quality 0 (no position).
NmeaGga gga(double wire_time, const navigation::PositionFixSample& s,
            const navigation::LocalTangentPlane& plane, double fix_stddev) noexcept {
  NmeaGga g;
  g.utc_seconds = wire_time;
  if (!s.fix) {
    return g;
  }
  const Eigen::Vector3d geodetic = plane.toGeodetic(s.position);
  g.latitude_deg = geodetic.x();
  g.longitude_deg = geodetic.y();
  g.quality = 1;
  g.satellites = 8;
  g.hdop = s.stddev.x() / fix_stddev;
  g.altitude = geodetic.z();
  return g;
}

}  // namespace

NavStream navStreamOf(const navigation::AidingSample& sample) noexcept {
  if (std::holds_alternative<navigation::AttitudeSample>(sample) ||
      std::holds_alternative<navigation::HeadingSample>(sample)) {
    return NavStream::kAhrs;
  }
  if (std::holds_alternative<navigation::DvlSample>(sample)) {
    return NavStream::kDvl;
  }
  if (std::holds_alternative<navigation::DepthSample>(sample)) {
    return NavStream::kDepth;
  }
  return NavStream::kGps;
}

NavSampleEncoder::NavSampleEncoder(const NavSensorsConfig& sensors)
    : sensors_(sensors),
      plane_(sensors.gps ? sensors.gps->origin_latitude : 0.0,
             sensors.gps ? sensors.gps->origin_longitude : 0.0) {}

bool NavSampleEncoder::encodeImu(const navigation::ImuSample& imu,
                                 const navigation::AttitudeSample& attitude,
                                 EncodedNavSample& out) noexcept {
  const NmeaAttitude a = nmeaAttitude(attitude.orientation);
  NmeaVnymr m;
  m.yaw_deg = a.heading_deg;
  m.pitch_deg = a.pitch_deg;
  m.roll_deg = a.roll_deg;
  for (int i = 0; i < 3; ++i) {
    m.acceleration[i] = imu.specific_force[i];
    m.angular_rate[i] = imu.angular_velocity[i];
  }
  out.stream = NavStream::kImu;
  out.size = encodeVnymr(reinterpret_cast<char*>(out.bytes.data()), out.bytes.size(), m);
  return out.size > 0;
}

bool NavSampleEncoder::encodeAiding(double wire_time, const navigation::AidingSample& sample,
                                    EncodedNavSample& out) noexcept {
  out.stream = navStreamOf(sample);
  out.size = 0;
  char* b = reinterpret_cast<char*>(out.bytes.data());
  const std::size_t n = out.bytes.size();
  if (const auto* attitude = std::get_if<navigation::AttitudeSample>(&sample)) {
    out.size = encodePashr(b, n, wire_time, nmeaAttitude(attitude->orientation));
  } else if (const auto* heading = std::get_if<navigation::HeadingSample>(&sample)) {
    out.size = encodeHdt(b, n, "HE", {headingDeg(heading->heading)});
  } else if (const auto* depth = std::get_if<navigation::DepthSample>(&sample)) {
    out.size = encodeDpt(b, n, "YX", {depth->depth, 0.0});
  } else if (const auto* dvl = std::get_if<navigation::DvlSample>(&sample)) {
    const double beam_angle = sensors_.dvl ? sensors_.dvl->beam_angle_deg : 25.0;
    out.size =
        encodePd0(dvlEnsemble(wire_time, *dvl, beam_angle, ++ensemble_), true, out.bytes.data(), n);
  } else if (sensors_.gps) {
    const auto& fix = std::get<navigation::PositionFixSample>(sample);
    out.size = encodeGga(b, n, "GP", gga(wire_time, fix, plane_, sensors_.gps->fix_stddev));
  }
  return out.size > 0;
}

}  // namespace uvms::drivers
