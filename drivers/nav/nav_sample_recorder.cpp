#include "drivers/nav/nav_sample_recorder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <variant>

#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/pd0_encoder.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace uvms::drivers {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::size_t kSentence = 200;                 // longer than any sentence we write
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

// The ensemble clock (yy mm dd hh mm ss hundredths): the receive time's time
// of day on 1 January 2024.
std::array<std::uint8_t, 7> ensembleClock(double receive_time) noexcept {
  const double day = std::fmod(std::max(receive_time, 0.0), 86400.0);
  const auto hundredths = static_cast<long>(day * 100.0);
  return {24,
          1,
          1,
          static_cast<std::uint8_t>(hundredths / 360000),
          static_cast<std::uint8_t>(hundredths / 6000 % 60),
          static_cast<std::uint8_t>(hundredths / 100 % 60),
          static_cast<std::uint8_t>(hundredths % 100)};
}

}  // namespace

NavSampleRecorder::NavSampleRecorder(const std::string& path, const NavSensorsConfig& sensors)
    : writer_(path),
      sensors_(sensors),
      plane_(sensors.gps ? sensors.gps->origin_latitude : 0.0,
             sensors.gps ? sensors.gps->origin_longitude : 0.0) {}

bool NavSampleRecorder::write(double receive_time, NavStream stream, const void* data,
                              std::size_t size) noexcept {
  if (size == 0 ||
      !writer_.write(receive_time, stream, static_cast<const std::uint8_t*>(data), size)) {
    ++failures_;
    return false;
  }
  ++records_;
  return true;
}

bool NavSampleRecorder::recordImu(double receive_time, const navigation::ImuSample& imu,
                                  const navigation::AttitudeSample& attitude) noexcept {
  const NmeaAttitude a = nmeaAttitude(attitude.orientation);
  NmeaVnymr m;
  m.yaw_deg = a.heading_deg;
  m.pitch_deg = a.pitch_deg;
  m.roll_deg = a.roll_deg;
  for (int i = 0; i < 3; ++i) {
    m.acceleration[i] = imu.specific_force[i];
    m.angular_rate[i] = imu.angular_velocity[i];
  }
  std::array<char, kSentence> b;
  return write(receive_time, NavStream::kImu, b.data(), encodeVnymr(b.data(), b.size(), m));
}

bool NavSampleRecorder::recordAiding(double receive_time,
                                     const navigation::AidingSample& sample) noexcept {
  std::array<char, kSentence> b;
  if (const auto* s = std::get_if<navigation::AttitudeSample>(&sample)) {
    const std::size_t n =
        encodePashr(b.data(), b.size(), receive_time, nmeaAttitude(s->orientation));
    return write(receive_time, NavStream::kAhrs, b.data(), n);
  }
  if (const auto* s = std::get_if<navigation::HeadingSample>(&sample)) {
    const std::size_t n = encodeHdt(b.data(), b.size(), "HE", {headingDeg(s->heading)});
    return write(receive_time, NavStream::kAhrs, b.data(), n);
  }
  if (const auto* s = std::get_if<navigation::DepthSample>(&sample)) {
    const std::size_t n = encodeDpt(b.data(), b.size(), "YX", {s->depth, 0.0});
    return write(receive_time, NavStream::kDepth, b.data(), n);
  }
  if (const auto* s = std::get_if<navigation::DvlSample>(&sample))
    return dvl(receive_time, *s);
  return fix(receive_time, std::get<navigation::PositionFixSample>(sample));
}

bool NavSampleRecorder::dvl(double receive_time, const navigation::DvlSample& s) noexcept {
  Pd0Ensemble e;
  e.has_fixed = e.has_variable = e.has_bottom = true;
  e.fixed.firmware_version = 51;
  e.fixed.firmware_revision = 40;
  e.fixed.system_configuration = kSystemConfiguration;
  e.fixed.beams = 4;
  e.fixed.cells = 1;
  e.fixed.coordinate_transform = kCoordinatesInstrument;
  e.fixed.beam_angle_deg = sensors_.dvl ? sensors_.dvl->beam_angle_deg : 25.0;
  e.variable.ensemble_number = ++ensemble_;
  e.variable.rtc = ensembleClock(receive_time);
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
  std::array<std::uint8_t, 256> bytes;
  return write(receive_time, NavStream::kDvl, bytes.data(),
               encodePd0(e, true, bytes.data(), bytes.size()));
}

bool NavSampleRecorder::fix(double receive_time, const navigation::PositionFixSample& s) noexcept {
  if (!sensors_.gps) {
    ++failures_;
    return false;
  }
  const Eigen::Vector3d geodetic = plane_.toGeodetic(s.position);
  NmeaGga g;
  g.utc_seconds = receive_time;
  g.latitude_deg = geodetic.x();
  g.longitude_deg = geodetic.y();
  g.quality = 1;
  g.satellites = 8;
  g.hdop = s.stddev.x() / sensors_.gps->fix_stddev;
  g.altitude = geodetic.z();
  std::array<char, kSentence> b;
  return write(receive_time, NavStream::kGps, b.data(), encodeGga(b.data(), b.size(), "GP", g));
}

}  // namespace uvms::drivers
