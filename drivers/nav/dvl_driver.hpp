#pragma once

// The DVL over a byte transport: PD0 ensembles (or PD6 lines) in, DvlSample
// out, stamped with the host's receive time minus the configured latency.
// Bottom-track velocity is taken in instrument (or ship) coordinates, the
// frame the filter's DVL mount describes: set the DVL to EX = 01xxx or
// 10xxx. Beam and earth coordinates are counted and not used (earth
// velocity would carry the DVL's own compass into the filter).

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/nav/aiding_queue.hpp"
#include "drivers/nav/nav_sensor_config.hpp"
#include "drivers/nav/pd0.hpp"
#include "drivers/nav/pd6.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::drivers {

/// Counters of the DVL driver beyond its parser's.
struct DvlDriverStats {
  std::uint64_t samples = 0;          ///< DvlSamples queued
  std::uint64_t no_bottom_track = 0;  ///< ensembles without a bottom-track type
  std::uint64_t unsupported_coordinates = 0;
  std::uint64_t beam_angle_mismatch = 0;  ///< fixed leader reports another beam angle
};

/// Polled from the control tick; never throws or allocates.
class DvlDriver {
 public:
  DvlDriver(ByteTransport& transport, const Clock& clock, const DvlDriverConfig& config) noexcept
      : transport_(transport), clock_(clock), config_(config) {}

  /// Reads what has arrived and queues one DvlSample per ensemble (PD0) or
  /// :BI record (PD6); loss of bottom lock gives a sample with
  /// bottom_lock = false.
  void poll(AidingQueue& out) noexcept;

  /// Feeds bytes directly (for replay of recordings), stamping with `now`.
  void consume(const std::uint8_t* data, std::size_t size, double now, AidingQueue& out) noexcept;

  const DvlDriverStats& stats() const noexcept { return stats_; }
  const Pd0Framer& pd0() const noexcept { return pd0_; }
  const Pd6Parser& pd6() const noexcept { return pd6_; }

 private:
  void handle(const Pd0Ensemble& e, double stamp, AidingQueue& out) noexcept;
  void handle(const Pd6Record& r, double stamp, AidingQueue& out) noexcept;

  ByteTransport& transport_;
  const Clock& clock_;
  const DvlDriverConfig config_;
  Pd0Framer pd0_;
  Pd6Parser pd6_;
  Pd0Ensemble ensemble_;
  double pd6_altitude_ = 0.0;  // from the last :BD record
  DvlDriverStats stats_;
};

}  // namespace uvms::drivers
