#include "drivers/nav/ins_nmea_driver.hpp"

#include <cmath>

#include "drivers/nav/nmea_nav_driver.hpp"
#include "drivers/nav/stream_loops.hpp"

namespace uvms::drivers {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kKnot = 1852.0 / 3600.0;  // [m/s], the international nautical mile
}  // namespace

InsNmeaDriver::InsNmeaDriver(ByteTransport& transport, const Clock& clock,
                             const NmeaDriverConfig& config) noexcept
    : transport_(transport),
      clock_(clock),
      config_(config),
      plane_(config.origin_latitude, config.origin_longitude) {
  estimate_.covariance.setZero();
  estimate_.status.missing.fill(true);
}

void InsNmeaDriver::poll() noexcept {
  drainTransport(transport_, clock_,
                 [&](const std::uint8_t* data, std::size_t size, double now) noexcept {
                   consume(data, size, now);
                 });
}

void InsNmeaDriver::consume(const std::uint8_t* data, std::size_t size, double now) noexcept {
  const double stamp = now - config_.link.latency;
  forEachRecord<NmeaSentence>(framer_, data, size,
                              [&](const NmeaSentence& s) noexcept { handle(s, stamp); });
}

void InsNmeaDriver::handle(const NmeaSentence& s, double stamp) noexcept {
  navigation::NavigationState& x = estimate_.state;
  NmeaDecode result = NmeaDecode::kOk;
  switch (nmeaKind(s)) {
    case NmeaKind::kGga: {
      NmeaGga g;
      result = decodeGga(s, g);
      if (result == NmeaDecode::kOk) {
        x.position = plane_.toNed(g.latitude_deg, g.longitude_deg);
        x.position.z() = -g.altitude;
        position_stamp_ = stamp;
      }
      break;
    }
    case NmeaKind::kRmc: {
      NmeaRmc r;
      result = decodeRmc(s, r);
      if (result == NmeaDecode::kOk) {
        const double speed = r.speed_knots * kKnot;
        x.velocity.x() = speed * std::cos(r.course_deg * kDeg);
        x.velocity.y() = speed * std::sin(r.course_deg * kDeg);
        velocity_stamp_ = stamp;
      }
      break;
    }
    case NmeaKind::kPsxn24: {
      NmeaRates rates;
      result = decodePsxn24(s, rates);
      if (result == NmeaDecode::kOk) {
        x.velocity.z() = rates.vertical_velocity;
        body_rates_ =
            Eigen::Vector3d(rates.roll_rate_deg_s, rates.pitch_rate_deg_s, rates.yaw_rate_deg_s) *
            kDeg;
        vertical_stamp_ = stamp;
      }
      break;
    }
    case NmeaKind::kPashr:
    case NmeaKind::kPrdid:
    case NmeaKind::kPsxn23: {
      NmeaAttitude a;
      result = decodeAttitude(s, a);
      if (result == NmeaDecode::kOk) {
        x.orientation = attitudeFromNmea(a.roll_deg, a.pitch_deg, a.heading_deg);
        publish(stamp);
      }
      break;
    }
    default:
      return;
  }
  if (result == NmeaDecode::kMalformed)
    ++malformed_;
}

void InsNmeaDriver::publish(double stamp) noexcept {
  navigation::NavigationEstimate& e = estimate_;
  e.stamp = stamp;
  e.linear_velocity = e.state.orientation.conjugate() * e.state.velocity;
  // $PSXN,24 rates taken as body rates: equal to the Euler rates at small
  // roll and pitch, which is all the sentence's description promises.
  e.angular_velocity = body_rates_;
  auto& missing = e.status.missing;
  missing.fill(false);
  missing[static_cast<int>(navigation::Aiding::kPosition)] =
      !(stamp - position_stamp_ <= config_.timeout);
  missing[static_cast<int>(navigation::Aiding::kDvl)] =
      !(stamp - velocity_stamp_ <= config_.timeout && stamp - vertical_stamp_ <= config_.timeout);
  e.status.initialized = true;
  e.status.valid = !missing[static_cast<int>(navigation::Aiding::kPosition)] &&
                   !missing[static_cast<int>(navigation::Aiding::kDvl)];
}

}  // namespace uvms::drivers
