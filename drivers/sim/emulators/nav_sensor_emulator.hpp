#pragma once

// One navigation sensor on its wire (a pseudo-terminal or UDP): the bytes of
// each of its samples (NavSampleEncoder's, one sentence or ensemble) leave
// at the sample's measurement time plus the sensor's latency, the latency
// the vehicle's driver is configured with (navigation.yaml), so that the
// driver, which stamps a sample with its receive time minus that latency,
// gets the measurement time back. Release happens in the first update at
// or after that time: up to one emulator tick late. Then the device's
// faults (silent, late, corrupt) and the wire's limits (stream_output.hpp).
// The sensor has no fault report of its own on its wire.

#include <cstddef>
#include <memory>

#include "drivers/nav/nav_sample_encoder.hpp"
#include "drivers/nav/nav_stream.hpp"
#include "drivers/serial/byte_transport.hpp"
#include "drivers/sim/emulators/delay_line.hpp"
#include "drivers/sim/emulators/emulated_device.hpp"
#include "drivers/sim/emulators/stream_output.hpp"

namespace uvms::drivers::emulators {

/// A navigation sensor's stream with its latency, faults and counters.
class NavSensorEmulator final : public EmulatedDevice {
 public:
  /// Samples waiting for their latency: a second of the 100 Hz IMU (the
  /// largest latency navigation.yaml accepts is 1 s); more are dropped.
  static constexpr std::size_t kInFlight = 128;

  /// `latency` [s] >= 0; the emulator owns `wire`.
  NavSensorEmulator(NavStream stream, double latency, std::unique_ptr<ByteTransport> wire);

  /// "imu", "dvl", "ahrs", "gps", "depth" (the fault schedule's names).
  const char* name() const noexcept override { return navStreamName(stream_); }
  bool reportsFaults() const noexcept override { return false; }
  NavStream stream() const noexcept { return stream_; }
  /// [s] from a sample's measurement to its bytes on the wire.
  double latency() const noexcept { return latency_; }

  /// Queues the bytes of a sample measured at `measurement_time` [s].
  /// Allocation-free.
  void queue(const EncodedNavSample& sample, double measurement_time) noexcept;
  /// Counts a sample that could not be encoded as dropped.
  void countUnencoded() noexcept { output_.countDropped(0); }
  /// Writes what is due at `now` [s]. Never blocks or allocates.
  void update(double now) noexcept override;

  const StreamStats& streamStats() const noexcept { return output_.stats(); }

 private:
  const NavStream stream_;
  const double latency_;
  std::unique_ptr<ByteTransport> wire_;
  StreamOutput output_;
  DelayLine<StreamMessage, kInFlight> in_flight_;
};

}  // namespace uvms::drivers::emulators
