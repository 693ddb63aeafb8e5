#pragma once

// The camera device over cv::VideoCapture: a V4L2 device, a stream (a URL
// through FFmpeg, or a GStreamer pipeline ending in an appsink), a video
// file or an image sequence all go through the same read/convert/stamp
// path, so a recording replays exactly as the live camera runs. The backend
// is named in the YAML (camera_source_config.hpp), never probed.

#include <string>

#include <opencv2/videoio.hpp>

#include "drivers/camera/camera_driver.hpp"
#include "drivers/camera/camera_source_config.hpp"
#include "drivers/camera/frame_cadence.hpp"
#include "libuvms/common/clock.hpp"

namespace uvms::drivers {

/// A CameraDriver reading frames with OpenCV, converting them to 8-bit
/// grayscale and stamping them clock.now() - latency at arrival.
class OpenCvCaptureCamera final : public CameraDriver {
 public:
  /// Opens `source` with its API: v4l2 takes a device path or an index (and
  /// is asked for `image_size`), gstreamer a pipeline, ffmpeg a URL or file,
  /// images a printf pattern, any lets OpenCV choose. A live GStreamer
  /// source is open once its first frame has arrived (OpenCV negotiates the
  /// size from it): this blocks until then. Throws std::runtime_error naming
  /// the source and API when it cannot be opened.
  OpenCvCaptureCamera(const OpenCvSource& source, const CameraSourceConfig& timing,
                      cv::Size image_size, const Clock& clock);

  /// Reads the next frame (blocking until it arrives), stamped
  /// clock.now() - latency. False at the end of a file or stream, or when
  /// the frame has another size than the calibration's (the intrinsics
  /// would be wrong) or an unsupported format; then failure() says why. No
  /// allocation once `frame.image` has the calibrated size.
  bool grab(CameraFrame& frame) override;

  const std::string& failure() const noexcept override { return failure_; }
  const CameraStatistics& statistics() const noexcept override { return statistics_; }

 private:
  bool fail(const std::string& why);

  std::string name_;  // "api 'uri'", for messages
  cv::Size image_size_;
  double latency_;
  const Clock& clock_;
  cv::VideoCapture video_;
  cv::Mat raw_;
  FrameCadence cadence_;
  CameraStatistics statistics_;
  std::string failure_;
};

}  // namespace uvms::drivers
