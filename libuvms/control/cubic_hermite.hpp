#pragma once

// One segment of a cubic Hermite spline: the cubic through (0, p0) and
// (T, p1) with slopes v0 and v1 there. Chaining segments through waypoints
// with given velocities gives a trajectory whose position and velocity are
// continuous at every waypoint (acceleration in general is not).

#include <algorithm>
#include <cmath>

namespace uvms {

/// Position, velocity and acceleration of a spline at one instant.
struct HermiteSample {
  double position = 0.0;
  double velocity = 0.0;
  double acceleration = 0.0;
};

/// The segment from (p0, v0) at time 0 to (p1, v1) at time T > 0, sampled
/// at t (clamped to [0, T]).
inline HermiteSample cubicHermite(double p0, double v0, double p1, double v1, double T,
                                  double t) noexcept {
  const double s = t <= 0.0 ? 0.0 : (t >= T ? 1.0 : t / T);
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double m0 = T * v0;  // slopes in the normalized time s
  const double m1 = T * v1;
  HermiteSample out;
  out.position = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
                 (s3 - s2) * m1;
  out.velocity = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 +
                  (3 * s2 - 2 * s) * m1) /
                 T;
  out.acceleration =
      ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) / (T * T);
  return out;
}

/// Extremes of a segment over [0, T]: what must fit in a joint's limits.
struct HermiteBounds {
  double min_position = 0.0;
  double max_position = 0.0;
  double max_speed = 0.0;  ///< max |velocity|
};

/// Exact bounds of the segment cubicHermite(p0, v0, p1, v1, T, .): the
/// velocity is a quadratic in t, so its extremes are at the ends or its
/// vertex, and the position's at the ends or the velocity's roots.
inline HermiteBounds cubicHermiteBounds(double p0, double v0, double p1, double v1,
                                        double T) noexcept {
  // T v(s) = a s^2 + b s + c in the normalized time s = t / T.
  const double m0 = T * v0;
  const double m1 = T * v1;
  const double a = 6 * p0 + 3 * m0 - 6 * p1 + 3 * m1;
  const double b = -6 * p0 - 4 * m0 + 6 * p1 - 2 * m1;
  const double c = m0;
  HermiteBounds out;
  out.min_position = std::min(p0, p1);
  out.max_position = std::max(p0, p1);
  out.max_speed = std::max(std::abs(v0), std::abs(v1));
  auto include_position = [&](double s) {
    if (s > 0.0 && s < 1.0) {
      const double p = cubicHermite(p0, v0, p1, v1, T, s * T).position;
      out.min_position = std::min(out.min_position, p);
      out.max_position = std::max(out.max_position, p);
    }
  };
  if (a != 0.0) {
    const double vertex = -b / (2 * a);
    if (vertex > 0.0 && vertex < 1.0) {
      out.max_speed = std::max(out.max_speed, std::abs(c - b * b / (4 * a)) / T);
    }
    const double discriminant = b * b - 4 * a * c;
    if (discriminant >= 0.0) {
      // The cancellation-free form of the roots, q / a and c / q: `a` is a
      // sum of O(1) terms that cancel for a nearly quadratic segment and then
      // comes out as round-off (fused multiply-adds on aarch64 give 1e-16
      // where x86-64 gives 0), and (-b +- root) / 2a would lose the finite
      // root in that round-off.
      const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
      if (q != 0.0) {
        include_position(c / q);
        include_position(q / a);
      }
    }
  } else if (b != 0.0) {
    include_position(-c / b);
  }
  return out;
}

}  // namespace uvms
