#pragma once

// A GenICam camera (GigE Vision, as the Girona1000's forward camera; USB3
// Vision the same way) through Aravis 0.8. Opened by id or the first one
// found, set to Mono8 at the calibrated size (and the exposure, gain and
// frame rate the YAML gives), streaming into a pool of buffers allocated
// once at start: grab() copies the newest filled buffer into the frame and
// gives it back to the stream, so nothing is allocated per frame.
//
// Time stamps: with `timestamps: camera` the buffer's time stamp (latched
// by the camera at the frame's start on its own clock; Aravis gives it in
// ns) is mapped onto the injected clock by DeviceClockMapper (the lower
// envelope of arrival - camera time, 100 ppm of drift allowed), then the
// latency is subtracted; a buffer without one (time stamp 0) and
// `timestamps: arrival` use the arrival time minus the latency.

#include <string>

#include <opencv2/core.hpp>

#include "drivers/camera/camera_driver.hpp"
#include "drivers/camera/camera_source_config.hpp"
#include "drivers/camera/device_clock_mapper.hpp"
#include "drivers/camera/frame_cadence.hpp"
#include "libuvms/common/clock.hpp"

// Aravis's GObject types, kept out of our headers.
struct _ArvCamera;
struct _ArvStream;

namespace uvms::drivers {

/// A CameraDriver over an Aravis camera and stream.
class AravisCamera final : public CameraDriver {
 public:
  /// Opens and configures the camera and starts acquisition. Throws
  /// std::runtime_error naming the camera and Aravis's message when it
  /// cannot be opened, refuses a setting, or streams another size than
  /// `image_size` (the calibration's).
  AravisCamera(const AravisSource& source, const CameraSourceConfig& timing, cv::Size image_size,
               const Clock& clock);
  ~AravisCamera() override;
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  /// Waits up to two frame periods for a buffer. False on a timeout, an
  /// incomplete or failed buffer (its status named in failure()) or one of
  /// another size or pixel format; the buffer goes back to the pool either
  /// way. No allocation once `frame.image` has the calibrated size.
  bool grab(CameraFrame& frame) override;

  const std::string& failure() const noexcept override { return failure_; }
  const CameraStatistics& statistics() const noexcept override { return statistics_; }

  /// The camera's "vendor model serial", as Aravis reads it.
  const std::string& description() const noexcept { return description_; }

 private:
  bool fail(const std::string& why);

  cv::Size image_size_;
  double latency_;
  FrameTimestamps timestamps_;
  long timeout_us_;
  const Clock& clock_;
  _ArvCamera* camera_ = nullptr;
  _ArvStream* stream_ = nullptr;
  std::string description_;
  DeviceClockMapper device_clock_;
  FrameCadence cadence_;
  CameraStatistics statistics_;
  std::string failure_;
};

}  // namespace uvms::drivers
