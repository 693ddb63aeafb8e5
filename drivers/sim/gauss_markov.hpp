#pragma once

// A first-order Gauss-Markov process, the usual model of a sensor error that
// wanders slowly (an INS's attitude error, a bias that is not quite
// constant): stationary, standard deviation sigma, correlation time tau,
// sampled exactly at any step: x' = phi x + sigma sqrt(1 - phi^2) n with
// phi = exp(-dt / tau) (Maybeck, "Stochastic Models, Estimation and
// Control", vol. 1, 1979, section 4.11).

#include <cmath>

#include "drivers/sim/navigation_sensor_parameters.hpp"
#include "drivers/sim/noise_stream.hpp"

namespace uvms::drivers::sim {

/// One scalar Gauss-Markov error, started from its stationary distribution.
class GaussMarkov {
 public:
  GaussMarkov(const MarkovError& error, NoiseStream& noise) noexcept
      : error_(error), value_(noise.gaussian(error.sigma)) {}

  /// Advances by `dt` [s] and returns the new value. Allocation-free.
  double step(double dt, NoiseStream& noise) noexcept {
    if (error_.sigma > 0.0 && dt > 0.0) {
      const double phi = std::exp(-dt / error_.time);
      value_ = phi * value_ + noise.gaussian(error_.sigma * std::sqrt(1.0 - phi * phi));
    }
    return value_;
  }
  double value() const noexcept { return value_; }

 private:
  MarkovError error_;
  double value_;
};

}  // namespace uvms::drivers::sim
