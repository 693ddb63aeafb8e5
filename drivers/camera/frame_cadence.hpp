#pragma once

// Late and dropped frames from the arrival times alone: a camera streaming
// at `rate` delivers one frame per period, so a longer gap between two
// arrivals is a late frame, and every whole period in it beyond the first a
// frame that never came. Both drivers count with it.

#include "drivers/camera/camera_driver.hpp"

namespace uvms::drivers {

/// Counts late and dropped frames into CameraStatistics.
class FrameCadence {
 public:
  /// `rate` [Hz] > 0: the camera's frame rate.
  explicit FrameCadence(double rate) noexcept : period_(1.0 / rate) {}

  /// A frame arrived at `arrival` [s]: updates `frames`, `late_frames` and
  /// `dropped_frames`. Allocation-free.
  void onFrame(double arrival, CameraStatistics& statistics) noexcept;

 private:
  double period_;
  double last_arrival_ = 0.0;
  bool started_ = false;
};

}  // namespace uvms::drivers
