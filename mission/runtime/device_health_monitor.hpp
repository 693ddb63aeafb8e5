#pragma once

// Latched device faults (issue 21): the control tick reads every device's
// health once per tick; a vehicle device that reports kFault while control
// runs is latched, and stays latched when the device reports ok again,
// until the mission clears it (ClearFault): a device that comes back is
// never used again silently. Every change of a device's reported state, and
// every latch and clear, is a HealthEvent for telemetry and the log, kept in
// a ring preallocated at construction (the tick allocates nothing) and
// numbered from 0, so a reader after the tick takes those it has not seen.
//
// Some devices are watched only: reported like the others, never latched.
// The CP meter is the survey's instrument, not the vehicle's: its fault fails
// the CP reading node instead (VehicleDevices::cp_meter). The navigation's
// sensors (DVL, pressure, GPS, INS) and the camera are named when their link
// goes silent, but the vehicle acts on what their loss does (the navigation
// device's own validity, the localization that needs the camera), not on
// the loss itself: the filter coasts without a DVL fix, and a camera is not
// needed once the structure is localized.

#include <cstddef>
#include <string_view>
#include <vector>

#include "drivers/interfaces/device.hpp"

namespace uvms::mission {

/// What changed about a device's health.
enum class HealthChange {
  kReported,  ///< the device reports a new state (still latched if it was)
  kLatched,   ///< its fault latched: the tick stops using it
  kCleared,   ///< the mission cleared its latch (it reported ok)
};

[[nodiscard]] const char* toString(HealthChange change) noexcept;

/// One health transition, as the tick saw it.
struct HealthEvent {
  double time = 0.0;  ///< [s]
  int device = -1;    ///< index in the monitor's device list
  HealthChange change = HealthChange::kReported;
  drivers::DeviceState state = drivers::DeviceState::kOffline;  ///< reported state now
  const char* reason = "";  ///< the device's reason (static storage)
  bool latched = false;     ///< the device's latch after this event
  /// [s] the device's last valid feedback then (DeviceHealth::last_feedback,
  /// negative if none): a silent device's fault began there, a timeout
  /// before the event.
  double last_feedback = -1.0;
};

/// The devices' health over the run, with latching.
class DeviceHealthMonitor {
 public:
  /// Watches `latching` and `watched_only` (non-null, outliving the
  /// monitor), numbered in that order; only the faults of `latching` latch.
  /// The last `event_capacity` events are kept.
  DeviceHealthMonitor(const std::vector<const drivers::Device*>& latching,
                      const std::vector<const drivers::Device*>& watched_only,
                      std::size_t event_capacity);

  /// Reads every device's health at `now`; latches a fault only once
  /// arm() ran (the pre-start gate waits for the devices, it does not fault
  /// them). Allocation-free.
  void update(double now) noexcept;
  /// From here on, faults latch (control has begun).
  void arm() noexcept { armed_ = true; }

  /// The device called `name`, or -1.
  [[nodiscard]] int find(std::string_view name) const noexcept;
  [[nodiscard]] int deviceCount() const noexcept { return static_cast<int>(devices_.size()); }
  [[nodiscard]] const char* name(int device) const noexcept;
  [[nodiscard]] bool latched(int device) const noexcept;
  /// Whether the device's faults latch (false: it is watched only).
  [[nodiscard]] bool latches(int device) const noexcept;
  /// The reason the device gave when its fault latched ("" when not latched).
  [[nodiscard]] const char* latchedReason(int device) const noexcept;
  /// [s] when its fault latched (-1 when not latched).
  [[nodiscard]] double latchedSince(int device) const noexcept;
  /// The device's state as it reported it at the last update.
  [[nodiscard]] drivers::DeviceState reported(int device) const noexcept;
  /// The first latched device, or -1 when none is.
  [[nodiscard]] int firstLatched() const noexcept;

  /// Clears the device's latch at `now`; false (nothing changes) while the
  /// device does not report ok. A device not latched is cleared already.
  [[nodiscard]] bool clear(int device, double now) noexcept;

  /// Events so far: the next one will be number eventCount().
  [[nodiscard]] long eventCount() const noexcept { return count_; }
  /// Event number `sequence`, or null when it is not kept (overwritten by
  /// later ones, or not yet happened).
  [[nodiscard]] const HealthEvent* event(long sequence) const noexcept;

 private:
  struct Watched {
    const drivers::Device* device = nullptr;
    bool latches = true;
    drivers::DeviceState reported = drivers::DeviceState::kOffline;
    double last_feedback = -1.0;
    bool seen = false;
    bool latched = false;
    const char* latched_reason = "";
    double latched_since = -1.0;
  };

  void emit(double time, int device, HealthChange change, const char* reason) noexcept;

  std::vector<Watched> devices_;
  std::vector<HealthEvent> ring_;
  long count_ = 0;
  bool armed_ = false;
};

}  // namespace uvms::mission
