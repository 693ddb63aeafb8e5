#pragma once

// AHRS, GPS and depth sensors speaking NMEA 0183 over a byte transport:
// checked sentences in, typed navigation samples out, stamped with the
// host's receive time minus the configured latency.
//   $PASHR, $PRDID  -> AttitudeSample (sensor frame to NED)
//   $--HDT          -> HeadingSample
//   $--GGA          -> PositionFixSample in the local NED frame (north, east);
//                      quality 0 -> one without a fix (the receiver is
//                      alive, its antenna may be under water)
//   $--DPT          -> DepthSample (field 1: the sensor's depth)
//   $--XDR pressure -> DepthSample through (p - p_atm) / (rho g)
// Sentences of other kinds are counted and ignored.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/nav/aiding_queue.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/nav/nmea_messages.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "libuvms/common/clock.hpp"
#include "libuvms/navigation/local_tangent_plane.hpp"

namespace uvms::drivers {

/// Counters of the NMEA driver beyond its framer's.
struct NmeaDriverStats {
  std::uint64_t samples = 0;    ///< samples queued
  std::uint64_t malformed = 0;  ///< checksum fine, a field unusable
  std::uint64_t no_fix = 0;     ///< GGA quality 0 (queued without a fix), RMC status V
  std::uint64_t ignored = 0;    ///< sentence kinds this driver does not use
};

/// Body attitude from roll, pitch, heading [deg] as NMEA reports them
/// (z-y-x Euler angles of the sensor frame in NED).
Eigen::Quaterniond attitudeFromNmea(double roll_deg, double pitch_deg, double heading_deg) noexcept;

/// Polled from the control tick; never throws or allocates.
class NmeaNavDriver {
 public:
  NmeaNavDriver(ByteTransport& transport, const Clock& clock,
                const NmeaDriverConfig& config) noexcept;

  /// Reads what has arrived and queues the samples it decodes.
  void poll(AidingQueue& out) noexcept;
  /// Feeds bytes directly (replay of recordings), stamping with `now`.
  void consume(const std::uint8_t* data, std::size_t size, double now, AidingQueue& out) noexcept;

  const NmeaDriverStats& stats() const noexcept { return stats_; }
  const NmeaFramer& framer() const noexcept { return framer_; }

 private:
  void handle(const NmeaSentence& s, double stamp, AidingQueue& out) noexcept;
  void queue(const navigation::AidingSample& sample, AidingQueue& out) noexcept;

  ByteTransport& transport_;
  const Clock& clock_;
  const NmeaDriverConfig config_;
  const navigation::LocalTangentPlane plane_;
  NmeaFramer framer_;
  NmeaDriverStats stats_;
};

}  // namespace uvms::drivers
