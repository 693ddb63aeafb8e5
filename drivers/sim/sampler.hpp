#pragma once

// When a simulated sensor samples: every `period` from `next` on, checked
// after each physics step. A tolerance far below any step keeps
// t = k * period on its sample despite rounding in the accumulated time.

namespace uvms::drivers::sim {

/// A periodic sampling schedule.
struct Sampler {
  double period = 0.0;  ///< [s]
  double next = 0.0;    ///< [s] time of the next sample

  /// True (and the schedule advanced) when a sample is due at `t`.
  bool due(double t) noexcept {
    constexpr double kSlack = 1e-9;
    if (t + kSlack < next) {
      return false;
    }
    while (next <= t + kSlack) {
      next += period;
    }
    return true;
  }
};

}  // namespace uvms::drivers::sim
