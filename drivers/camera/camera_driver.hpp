#pragma once

// What the camera drivers add to CameraDevice: why the last grab failed and
// how the stream has gone, for bring-up (docs/deployment.md) and for the
// mission's log of the vision worker.

#include <cstdint>
#include <string>

#include "drivers/interfaces/camera_device.hpp"

namespace uvms::drivers {

/// Counters of a camera stream since it was opened.
struct CameraStatistics {
  std::uint64_t frames = 0;        ///< frames delivered by grab()
  std::uint64_t failed_grabs = 0;  ///< grab() calls that returned false
  /// Frames that arrived more than half a frame period after their slot
  /// (the gap since the previous frame exceeded 1.5 periods).
  std::uint64_t late_frames = 0;
  /// Frame slots that passed with no frame: a gap of g periods counts
  /// round(g) - 1 of them.
  std::uint64_t dropped_frames = 0;
};

/// A CameraDevice of drivers/camera: a real camera behind a driver.
class CameraDriver : public CameraDevice {
 public:
  /// Why the last grab() returned false ("" after a successful grab).
  virtual const std::string& failure() const noexcept = 0;
  virtual const CameraStatistics& statistics() const noexcept = 0;
};

}  // namespace uvms::drivers
