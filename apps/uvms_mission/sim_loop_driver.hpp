#pragma once

// The mission loop on the built-in simulator: the world moves by one control
// period after each tick (lock-step, so runs are reproducible and as fast as
// the machine allows), optionally paced to the wall clock by the vehicle's
// periodic timer (--realtime).

#include "apps/common/periodic_timer.hpp"
#include "drivers/sim/simulator.hpp"
#include "mission/runtime/mission_loop.hpp"

namespace uvms::apps {

/// LoopDriver over a Simulator.
class SimLoopDriver final : public mission::LoopDriver {
 public:
  /// `timer` may be null (no pacing); both must outlive the driver.
  SimLoopDriver(drivers::sim::Simulator& sim, PeriodicTimer* timer) noexcept
      : sim_(sim), timer_(timer) {}

  double now() const noexcept override { return sim_.clock().now(); }
  void waitForTick() noexcept override;
  void afterTick(double period) noexcept override { sim_.step(period); }

 private:
  drivers::sim::Simulator& sim_;
  PeriodicTimer* timer_;
};

}  // namespace uvms::apps
