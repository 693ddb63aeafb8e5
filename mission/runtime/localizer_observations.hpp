#pragma once

// What a camera localizer has observed so far, for telemetry (markers and
// fits as they happen) and for the CP probe's structure coordinates (the
// fit). Both localizers have it: the lock-step one on the caller's thread
// and the vehicle's on its vision worker, whose copies change only in
// poll(), on the thread that calls it.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "libuvms/localization/cylinder_fit.hpp"

namespace uvms::mission {

/// A marker of the latest processed frame, in NED.
struct DetectedMarker {
  int id = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] tag centre
};

/// Read access to a localizer's frames, detections and fits.
class LocalizerObservations {
 public:
  virtual ~LocalizerObservations() = default;
  /// Frames processed since start() (a change of the count is a new frame).
  virtual std::uint64_t framesProcessed() const noexcept = 0;
  /// The markers of the latest processed frame.
  virtual const std::vector<DetectedMarker>& latestMarkers() const noexcept = 0;
  /// Fits attempted since start().
  virtual std::uint64_t fitsAttempted() const noexcept = 0;
  /// The latest fit; the reference stays valid (updated in place).
  virtual const CylinderFit& latestFit() const noexcept = 0;
};

}  // namespace uvms::mission
