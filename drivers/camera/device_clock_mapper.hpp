#pragma once

// A camera's own time stamps (a GigE Vision camera latches one at the start
// of each frame, on its free-running clock) put on our clock. The offset
// between the two clocks is observed with every frame as arrival - device
// time, which is the true offset plus the transfer delay: never less than
// the offset, and close to it for the fastest frames. The estimate is the
// lower envelope of those observations, allowed to rise by `max_drift`
// seconds per second so that a camera clock running slower than ours is
// followed; the jitter of the transfer does not reach the stamps.

namespace uvms::drivers {

/// Maps device time stamps onto the injected clock.
class DeviceClockMapper {
 public:
  /// `max_drift` [s/s]: how fast the two clocks may drift apart.
  explicit DeviceClockMapper(double max_drift) noexcept : max_drift_(max_drift) {}

  /// The time on our clock of device time `device_time` [s], for a frame
  /// that arrived at `arrival` [s] (our clock). A device clock that steps
  /// back (camera reset) restarts the estimate. Allocation-free.
  [[nodiscard]] double map(double device_time, double arrival) noexcept;

 private:
  double max_drift_;
  double offset_ = 0.0;
  double last_device_time_ = 0.0;
  bool started_ = false;
};

}  // namespace uvms::drivers
