#include "drivers/nav/vnymr_imu_driver.hpp"

#include "drivers/nav/nmea_messages.hpp"
#include "drivers/nav/nmea_nav_driver.hpp"
#include "drivers/nav/stream_loops.hpp"

namespace uvms::drivers {

void VnymrImuDriver::poll(ImuQueue& imu, AidingQueue& aiding) noexcept {
  drainTransport(transport_, clock_,
                 [&](const std::uint8_t* data, std::size_t size, double now) noexcept {
                   consume(data, size, now, imu, aiding);
                 });
}

void VnymrImuDriver::consume(const std::uint8_t* data, std::size_t size, double now, ImuQueue& imu,
                             AidingQueue& aiding) noexcept {
  const double stamp = now - config_.link.latency;
  forEachRecord<NmeaSentence>(
      framer_, data, size, [&](const NmeaSentence& s) noexcept { handle(s, stamp, imu, aiding); });
}

void VnymrImuDriver::handle(const NmeaSentence& s, double stamp, ImuQueue& imu,
                            AidingQueue& aiding) noexcept {
  if (nmeaKind(s) != NmeaKind::kVnymr) {
    ++stats_.ignored;
    return;
  }
  NmeaVnymr m;
  if (decodeVnymr(s, m) != NmeaDecode::kOk) {
    ++stats_.malformed;
    return;
  }
  navigation::ImuSample sample;
  sample.stamp = stamp;
  sample.angular_velocity = {m.angular_rate[0], m.angular_rate[1], m.angular_rate[2]};
  sample.specific_force = {m.acceleration[0], m.acceleration[1], m.acceleration[2]};
  if (imu.push(sample))
    ++stats_.samples;
  if (config_.attitude) {
    aiding.push(
        navigation::AttitudeSample{stamp, attitudeFromNmea(m.roll_deg, m.pitch_deg, m.yaw_deg)});
  }
}

}  // namespace uvms::drivers
