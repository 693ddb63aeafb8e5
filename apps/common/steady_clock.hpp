#pragma once

// The vehicle's clock. Everything in uvms takes time from an injected
// uvms::Clock; on the vehicle that clock is CLOCK_MONOTONIC (never stepped by
// NTP or the operator, unlike the wall clock), counted from the moment the
// clock object is made so that mission times start near zero.

#include <cstdint>
#include <ctime>

#include "libuvms/common/clock.hpp"

namespace uvms::apps {

/// CLOCK_MONOTONIC in seconds since construction.
class SteadyClock final : public Clock {
 public:
  SteadyClock() noexcept;
  double now() const noexcept override;
  /// The absolute CLOCK_MONOTONIC time at which now() reads `t` [s] (what an
  /// absolute clock_nanosleep needs). `t` must be finite.
  timespec monotonicAt(double t) const noexcept;

 private:
  std::int64_t epoch_ns_;  ///< CLOCK_MONOTONIC at construction [ns]
};

}  // namespace uvms::apps
