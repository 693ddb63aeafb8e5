#pragma once

// The simulated camera on a live wire: the emulator's camera, streaming
// what the simulator's camera sees as raw RTP video on UDP
// (drivers/camera/rtp_raw_pipeline.hpp), for the vehicle's camera driver.
// The plant tick only records where the camera is at each exposure
// (SimCamera::expose, a pose copy under a short lock: the single-slot
// exchange between the two threads); rendering and sending run on the
// streamer's worker thread, which grabs the newest exposure, so a slow
// render skips frames instead of stalling the 100 Hz plant.
//
// Faults (fault schedule target `camera`): silent sends nothing; late
// sends each frame `delay` seconds after it was rendered (the worker holds
// it, so frames are skipped when the delay exceeds the period); corrupt
// sends the frame with every other band of 16 rows inverted (RTP raw video
// has no check a receiver could reject it by: the tags under those bands
// are lost or misread); `fault` is refused by the schedule (a camera has no
// fault report).

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

#include <opencv2/videoio.hpp>

#include "drivers/interfaces/camera_device.hpp"
#include "drivers/sim/emulators/emulated_device.hpp"

namespace uvms::drivers::emulators {

/// Corrupts `image` as the `corrupt` fault sends it: rows [32 k + 16,
/// 32 k + 32) inverted. Allocation-free.
void corruptFrame(cv::Mat& image);

/// The emulated camera: an EmulatedDevice named "camera" whose frames
/// leave on a worker thread.
class CameraStreamer final : public EmulatedDevice {
 public:
  /// Opens the sender to `host`:`port` (frames of `image_size`, the
  /// camera's, at `rate` [Hz], the caps' frame rate) and starts the worker grabbing from
  /// `camera`. `wake` must make a blocked camera.grab() return false (the
  /// simulator's SimCamera::close); stop() calls it. Throws
  /// std::runtime_error when GStreamer cannot open the sender.
  CameraStreamer(CameraDevice& camera, std::function<void()> wake, const std::string& host,
                 int port, cv::Size image_size, double rate);
  /// Stops the worker (stop()).
  ~CameraStreamer() override;
  CameraStreamer(const CameraStreamer&) = delete;
  CameraStreamer& operator=(const CameraStreamer&) = delete;

  const char* name() const noexcept override { return "camera"; }
  /// A camera stream has no fault report: the schedule refuses `fault`.
  bool reportsFaults() const noexcept override { return false; }
  /// Hands the schedule's faults to the worker and takes its counters into
  /// stats(). No lock, no allocation.
  void update(double now) noexcept override;

  /// Wakes and joins the worker and closes the sender; idempotent.
  void stop() noexcept;

 private:
  void run() noexcept;

  CameraDevice& camera_;
  std::function<void()> wake_;
  cv::VideoWriter writer_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> silent_{false};
  std::atomic<bool> corrupt_{false};
  std::atomic<double> delay_{0.0};
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> suppressed_{0};
  std::atomic<std::uint64_t> corrupted_{0};
  std::thread worker_;
};

}  // namespace uvms::drivers::emulators
