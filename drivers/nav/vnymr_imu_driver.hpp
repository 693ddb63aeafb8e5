#pragma once

// The IMU over a byte transport: VectorNav $VNYMR lines (nmea_messages.hpp)
// in, one ImuSample each (angular rate and specific force in the sensor
// frame, taken as the unit reports them: its acceleration is already the
// specific force) and, when configured, an AttitudeSample from its yaw,
// pitch and roll; stamped with the host's receive time minus the latency.

#include <cstddef>
#include <cstdint>

#include "drivers/nav/aiding_queue.hpp"
#include "drivers/nav/imu_queue.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/nmea_framer.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::drivers {

/// Counters of the IMU driver beyond its framer's.
struct ImuDriverStats {
  std::uint64_t samples = 0;    ///< ImuSamples queued
  std::uint64_t malformed = 0;  ///< checksum fine, a field unusable
  std::uint64_t ignored = 0;    ///< other sentences (the unit's replies, $VNERR...)
};

/// Polled from the control tick; never throws or allocates.
class VnymrImuDriver {
 public:
  VnymrImuDriver(ByteTransport& transport, const Clock& clock,
                 const ImuDriverConfig& config) noexcept
      : transport_(transport), clock_(clock), config_(config) {}

  /// Reads what has arrived and queues the samples it decodes.
  void poll(ImuQueue& imu, AidingQueue& aiding) noexcept;
  /// Feeds bytes directly (replay of recordings), stamping with `now`.
  void consume(const std::uint8_t* data, std::size_t size, double now, ImuQueue& imu,
               AidingQueue& aiding) noexcept;

  const ImuDriverStats& stats() const noexcept { return stats_; }
  const NmeaFramer& framer() const noexcept { return framer_; }

 private:
  void handle(const NmeaSentence& s, double stamp, ImuQueue& imu, AidingQueue& aiding) noexcept;

  ByteTransport& transport_;
  const Clock& clock_;
  const ImuDriverConfig config_;
  NmeaFramer framer_;
  ImuDriverStats stats_;
};

}  // namespace uvms::drivers
