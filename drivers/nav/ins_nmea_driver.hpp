#pragma once

// INS mode: a vehicle that carries a full inertial navigation system takes
// its solution as is instead of running our filter. The INS's NMEA output
// gives position ($--GGA, depth as negative altitude), horizontal velocity
// ($--RMC speed and course over ground), vertical velocity and body rates
// ($PSXN,24) and attitude ($PASHR, $PRDID or $PSXN,23); each attitude
// sentence closes a cycle and updates the estimate, stamped with the
// receive time minus the latency. The estimate is valid while every part
// arrived within `timeout`.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "libuvms/common/clock.hpp"
#include "libuvms/navigation/local_tangent_plane.hpp"
#include "libuvms/navigation/navigation_filter.hpp"

namespace uvms::drivers {

/// Polled from the control tick; never throws or allocates.
class InsNmeaDriver {
 public:
  /// config.timeout [s]: a part older than this makes the estimate invalid.
  InsNmeaDriver(ByteTransport& transport, const Clock& clock,
                const NmeaDriverConfig& config) noexcept;

  void poll() noexcept;
  /// Feeds bytes directly (replay), stamping with `now`.
  void consume(const std::uint8_t* data, std::size_t size, double now) noexcept;

  /// The INS's solution in the filter's output type; status.valid as above,
  /// status.missing per part (position, velocity, attitude) in the
  /// kPosition, kDvl and kAttitude slots. Covariance: not reported (zero).
  const navigation::NavigationEstimate& estimate() const noexcept { return estimate_; }
  std::uint64_t malformed() const noexcept { return malformed_; }
  const NmeaFramer& framer() const noexcept { return framer_; }

 private:
  void handle(const NmeaSentence& s, double stamp) noexcept;
  void publish(double stamp) noexcept;

  ByteTransport& transport_;
  const Clock& clock_;
  const NmeaDriverConfig config_;
  const navigation::LocalTangentPlane plane_;
  NmeaFramer framer_;
  navigation::NavigationEstimate estimate_;
  // Stamps of the newest position, horizontal velocity, vertical velocity.
  double position_stamp_ = -1e300;
  double velocity_stamp_ = -1e300;
  double vertical_stamp_ = -1e300;
  Eigen::Vector3d body_rates_ = Eigen::Vector3d::Zero();
  std::uint64_t malformed_ = 0;
};

}  // namespace uvms::drivers
