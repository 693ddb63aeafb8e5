#pragma once

// The simulated camera. The simulator exposes a frame at the camera rate by
// recording where the camera is at that instant (cheap, in the stepping
// thread); the image itself is rendered (marker_renderer.hpp) by whoever
// grabs it, normally the vision worker thread, so rendering never runs in
// the control tick. A grab returns the newest exposure not yet delivered;
// frames the consumer is too slow for are skipped, as with a real camera.
// The newest exposure's time is readable without rendering or locking, for
// a lock-step localizer that watches the camera's frame arrival in every
// phase but renders only the frames it localizes on.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include <Eigen/Geometry>

#include "drivers/interfaces/camera_device.hpp"
#include "drivers/sim/marker_renderer.hpp"

namespace uvms::drivers::sim {

/// CameraDevice of the simulator.
class SimCamera final : public CameraDevice {
 public:
  /// Throws std::invalid_argument (from the renderer) on a bad camera or structure.
  SimCamera(const CameraModel& camera, const MarkedCylinder& structure,
            const RenderOptions& options);

  /// Waits for an exposure newer than the last one delivered and renders it;
  /// false once close() has been called.
  bool grab(CameraFrame& frame) override;

  /// Renders the newest undelivered exposure if there is one, without
  /// waiting: for single-threaded, lock-step users (tests, deterministic runs).
  bool tryGrab(CameraFrame& frame);

  /// Records an exposure at `stamp` [s] with the optical frame at
  /// `world_T_camera` (NED). Called by the simulator; allocation-free.
  void expose(double stamp, const Eigen::Isometry3d& world_T_camera) noexcept;

  /// Ends the stream: pending and future grabs return false.
  void close() noexcept;

  /// Number of exposures so far.
  std::uint64_t exposures() const noexcept;
  /// Time [s] of the newest exposure, negative before the first; lock-free.
  double newestExposure() const noexcept { return newest_stamp_.load(std::memory_order_acquire); }

  const MarkerRenderer& renderer() const noexcept { return renderer_; }

 private:
  bool deliver(std::unique_lock<std::mutex>& lock, CameraFrame& frame);

  mutable std::mutex mutex_;
  std::condition_variable exposed_;
  std::uint64_t exposure_count_ = 0;
  std::uint64_t delivered_ = 0;
  double stamp_ = -1.0;
  Eigen::Isometry3d world_T_camera_ = Eigen::Isometry3d::Identity();
  bool closed_ = false;
  std::atomic<double> newest_stamp_{-1.0};

  std::mutex render_mutex_;  // the renderer is not thread-safe
  MarkerRenderer renderer_;
};

}  // namespace uvms::drivers::sim
