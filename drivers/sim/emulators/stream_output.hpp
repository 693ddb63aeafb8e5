#pragma once

// The transmit path of a device that only talks, a sentence or an ensemble
// at a time (the navigation sensors, the CP meter): whole messages through
// the device's faults (faulty_output.hpp) onto a byte transport. A message
// the transport cannot take whole (a pty whose reader lags or is absent,
// its buffers full) is dropped and counted, never cut, and never waits: the
// emulator's tick does not stall on a slow reader. `corrupt` flips the
// lowest bit of the third byte from the end: an NMEA sentence's last
// checksum digit ("*hh\r\n"), a PD0 ensemble's last byte before its
// checksum, so the receiver's check rejects it either way.

#include <array>
#include <cstddef>
#include <cstdint>

#include "drivers/serial/byte_transport.hpp"
#include "drivers/sim/emulators/emulated_device.hpp"
#include "drivers/sim/emulators/faulty_output.hpp"

namespace uvms::drivers::emulators {

/// One message of a stream: a sentence with its line end, or an ensemble.
struct StreamMessage {
  static constexpr std::size_t kCapacity = 256;
  std::array<std::uint8_t, kCapacity> bytes{};
  std::size_t size = 0;
};

/// What a stream put on its wire, and what it lost.
struct StreamStats {
  std::uint64_t samples = 0;  ///< messages written whole
  std::uint64_t bytes = 0;    ///< their bytes
  /// Messages lost: the wire or a queue was full, or the sample could not
  /// be encoded (a reading that is not a finite number).
  std::uint64_t dropped = 0;
  std::uint64_t dropped_bytes = 0;  ///< their bytes (none for one never encoded)
};

/// A talking device's messages through its faults onto its wire.
class StreamOutput {
 public:
  /// Messages a `late` fault can hold back; more are lost (counted as
  /// EmulatorStats::late_dropped).
  static constexpr std::size_t kLateCapacity = 128;

  /// `wire`, `faults` and `stats` (the device's) must outlive the output.
  StreamOutput(ByteTransport& wire, const DeviceFaults& faults, EmulatorStats& stats) noexcept
      : wire_(wire), faulty_(faults, stats) {}

  /// Sends `message` at `now` [s], damaged, delayed or suppressed as the
  /// faults say.
  void send(const StreamMessage& message, double now) noexcept;
  /// Writes the delayed messages whose time has come at `now` [s].
  void release(double now) noexcept;
  /// Counts a message lost before it reached the output (a full queue, a
  /// sample that could not be encoded: 0 bytes).
  void countDropped(std::size_t bytes) noexcept;

  const StreamStats& stats() const noexcept { return stats_; }

 private:
  void write(const StreamMessage& message) noexcept;

  ByteTransport& wire_;
  FaultyOutput<StreamMessage, kLateCapacity> faulty_;
  StreamStats stats_;
};

}  // namespace uvms::drivers::emulators
