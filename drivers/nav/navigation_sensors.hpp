#pragma once

// The seam between the navigation sensors and the navigation filter: the
// vehicle's sensor drivers (over serial and UDP) and the simulator's sensor
// models both deliver typed samples, stamped with the host time at which each
// measurement was valid (receive time minus the configured latency), through
// this one interface. The filter (FilteredNavigation) cannot tell them apart.

#include "drivers/nav/aiding_queue.hpp"
#include "drivers/nav/imu_queue.hpp"

namespace uvms::drivers {

/// The navigation sensors of a vehicle, polled once per control tick.
class NavigationSensors {
 public:
  virtual ~NavigationSensors() = default;
  /// Opens the sensors' links (may block for a bounded time; throws on
  /// configuration or transport errors, never in the tick).
  virtual void start(double now) = 0;
  /// Appends what arrived up to `now`: IMU samples oldest first, aiding
  /// samples in any order. Non-blocking, allocation-free, never throws.
  virtual void poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept = 0;
  /// Closes the links.
  virtual void stop() noexcept = 0;
};

}  // namespace uvms::drivers
