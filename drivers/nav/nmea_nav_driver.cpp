#include "drivers/nav/nmea_nav_driver.hpp"

#include <cmath>

#include "drivers/nav/stream_loops.hpp"

namespace uvms::drivers {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

Eigen::Quaterniond attitudeFromNmea(double roll_deg, double pitch_deg,
                                    double heading_deg) noexcept {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()));
}

NmeaNavDriver::NmeaNavDriver(ByteTransport& transport, const Clock& clock,
                             const NmeaDriverConfig& config) noexcept
    : transport_(transport),
      clock_(clock),
      config_(config),
      plane_(config.origin_latitude, config.origin_longitude) {}

void NmeaNavDriver::poll(AidingQueue& out) noexcept {
  drainTransport(transport_, clock_,
                 [&](const std::uint8_t* data, std::size_t size, double now) noexcept {
                   consume(data, size, now, out);
                 });
}

void NmeaNavDriver::consume(const std::uint8_t* data, std::size_t size, double now,
                            AidingQueue& out) noexcept {
  const double stamp = now - config_.link.latency;
  forEachRecord<NmeaSentence>(framer_, data, size,
                              [&](const NmeaSentence& s) noexcept { handle(s, stamp, out); });
}

void NmeaNavDriver::queue(const navigation::AidingSample& sample, AidingQueue& out) noexcept {
  if (out.push(sample))
    ++stats_.samples;
}

void NmeaNavDriver::handle(const NmeaSentence& s, double stamp, AidingQueue& out) noexcept {
  NmeaDecode result = NmeaDecode::kOk;
  switch (nmeaKind(s)) {
    case NmeaKind::kPashr:
    case NmeaKind::kPrdid:
    case NmeaKind::kPsxn23: {
      NmeaAttitude a;
      result = decodeAttitude(s, a);
      if (result == NmeaDecode::kOk) {
        queue(navigation::AttitudeSample{stamp,
                                         attitudeFromNmea(a.roll_deg, a.pitch_deg, a.heading_deg)},
              out);
      }
      break;
    }
    case NmeaKind::kHdt: {
      NmeaHeading h;
      result = decodeHdt(s, h);
      if (result == NmeaDecode::kOk) {
        queue(navigation::HeadingSample{stamp, std::remainder(h.heading_deg * kDeg, 2.0 * M_PI)},
              out);
      }
      break;
    }
    case NmeaKind::kGga: {
      NmeaGga g;
      result = decodeGga(s, g);
      navigation::PositionFixSample fix;
      fix.stamp = stamp;
      fix.has_down = false;
      if (result == NmeaDecode::kOk) {
        fix.position = plane_.toNed(g.latitude_deg, g.longitude_deg);
        fix.position.z() = 0.0;  // at the surface; depth comes from pressure
        const double sd = config_.fix_stddev * (g.hdop > 0.0 ? g.hdop : 1.0);
        fix.stddev = Eigen::Vector3d(sd, sd, sd);
      }
      if (result != NmeaDecode::kMalformed) {
        fix.fix = result == NmeaDecode::kOk;
        queue(fix, out);
      }
      break;
    }
    case NmeaKind::kDpt: {
      NmeaDepth d;
      result = decodeDpt(s, d);
      if (result == NmeaDecode::kOk)
        queue(navigation::DepthSample{stamp, d.depth}, out);
      break;
    }
    case NmeaKind::kXdr: {
      NmeaPressure p;
      result = decodeXdrPressure(s, p);
      if (result == NmeaDecode::kOk) {
        const double depth =
            (p.pascal - config_.atmospheric_pressure) / (config_.water_density * config_.gravity);
        queue(navigation::DepthSample{stamp, depth}, out);
      }
      break;
    }
    case NmeaKind::kRmc:
    case NmeaKind::kPsxn24:
    case NmeaKind::kVnymr:  // the IMU's stream (VnymrImuDriver)
    case NmeaKind::kUnknown:
      ++stats_.ignored;
      return;
  }
  if (result == NmeaDecode::kMalformed)
    ++stats_.malformed;
  if (result == NmeaDecode::kNoFix)
    ++stats_.no_fix;
}

}  // namespace uvms::drivers
