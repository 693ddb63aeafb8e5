#pragma once

// How uvms_nav prints the navigation filter's estimates: CSV (a header row,
// then a row per estimate) or JSON lines (an object per estimate), with the
// same fields: stamp [s], NED position [m], roll, pitch, yaw [rad] of the
// body in NED, NED velocity [m/s], position one-sigma per axis [m] and
// heading one-sigma [rad] from the covariance, the valid flag and the aiding
// sources missing. Numbers with 17 significant digits, exact for a double.

#include <ostream>

#include "libuvms/navigation/navigation_filter.hpp"

namespace uvms::apps {

enum class EstimateFormat { kCsv, kJsonl };

/// Writes estimates to a stream in one format.
class EstimateOutput {
 public:
  EstimateOutput(std::ostream& out, EstimateFormat format) : out_(out), format_(format) {}
  /// The CSV header row (nothing for JSON lines).
  void header();
  void write(const navigation::NavigationEstimate& estimate);

 private:
  std::ostream& out_;
  EstimateFormat format_;
};

}  // namespace uvms::apps
