#pragma once

// What the emulator process and the fault schedule see of every emulated
// device: a name (the schedule's target), a tick driven by the injected
// clock, and the faults it is subject to.

#include <cstdint>

#include "drivers/sim/emulators/device_faults.hpp"

namespace uvms::drivers::emulators {

/// Traffic counters of an emulated device.
struct EmulatorStats {
  std::uint64_t received = 0;      ///< frames or packets addressed to it and understood
  std::uint64_t sent = 0;          ///< frames or packets handed to the wire
  std::uint64_t suppressed = 0;    ///< not sent because the device was silent
  std::uint64_t corrupted = 0;     ///< sent damaged
  std::uint64_t late_dropped = 0;  ///< lost because the delay queue was full
};

/// One emulated device.
class EmulatedDevice {
 public:
  virtual ~EmulatedDevice() = default;
  /// "esc3", "drive5", "bravo", "bravo_ft": what a fault schedule names.
  virtual const char* name() const noexcept = 0;
  /// Reads what arrived, runs the device's own timers and behaviour at
  /// `now` [s], transmits what is due. Never blocks, sleeps or allocates.
  virtual void update(double now) noexcept = 0;
  /// Whether the device can report a fault of its own on its wire (the
  /// schedule's `fault`); devices that only stream data cannot.
  virtual bool reportsFaults() const noexcept { return true; }
  DeviceFaults& faults() noexcept { return faults_; }
  const DeviceFaults& faults() const noexcept { return faults_; }
  const EmulatorStats& stats() const noexcept { return stats_; }

 protected:
  DeviceFaults faults_;
  EmulatorStats stats_;
};

}  // namespace uvms::drivers::emulators
