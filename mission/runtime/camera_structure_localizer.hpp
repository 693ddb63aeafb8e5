#pragma once

// The StructureLocalizer over a camera: each frame's AprilTags are detected
// (libapriltag), put in NED with the vehicle pose at the frame's exposure
// time (PoseHistory), accumulated per marker (MarkerMap), and once enough
// markers are trusted the cylinder is fitted (Ceres) and the attach and
// probe setpoints generated. Everything runs in poll(), on the caller's
// thread, one frame per call: the simulator's lock-step keeps runs
// reproducible that way. On the vehicle, ThreadedStructureLocalizer runs it
// on the vision worker thread. A camera silent for longer than its frame
// timeout (CameraHealth) fails the localization at once: a fit on the
// frames from before the loss would be a fit on too little, unnoticed.

#include <cstdint>
#include <functional>
#include <vector>

#include "drivers/interfaces/camera_device.hpp"
#include "libuvms/localization/cylinder_fit.hpp"
#include "libuvms/localization/pose_history.hpp"
#include "mission/runtime/camera_health.hpp"
#include "mission/runtime/localizer_config.hpp"
#include "mission/runtime/localizer_observations.hpp"
#include "mission/runtime/marker_collector.hpp"
#include "mission/runtime/structure_localizer.hpp"

namespace uvms::mission {

/// Camera-based localization of the structure (LocalizeStructure's robot side).
class CameraStructureLocalizer final : public StructureLocalizer, public LocalizerObservations {
 public:
  /// Returns the newest frame not handed out yet; false when there is none.
  /// Lock-step users return at once; on the vision worker
  /// (ThreadedStructureLocalizer) it may wait up to a frame period.
  using FrameSource = std::function<bool(drivers::CameraFrame&)>;

  /// `frames` delivers the images; `newest_frame`, `frame_timeout` [s] and
  /// `clock` (outliving the localizer) make the camera's health
  /// (CameraHealth), which may be read on any thread. Throws
  /// std::invalid_argument on a bad camera, detector or timeout.
  CameraStructureLocalizer(const LocalizerConfig& config, FrameSource frames,
                           CameraHealth::NewestFrame newest_frame, double frame_timeout,
                           const Clock& clock);

  bool recordPose(double stamp, const Eigen::Isometry3d& world_T_body) noexcept override;

  void start(double now) override;
  /// Processes the newest frame; kFailed at once when the camera has been
  /// silent for longer than its timeout (CameraHealth::silent).
  Progress poll(double now, StructureFix& fix) override;
  const CameraHealth& camera() const noexcept override { return camera_; }

  // LocalizerObservations
  std::uint64_t framesProcessed() const noexcept override {
    return static_cast<std::uint64_t>(collector_.images());
  }
  const std::vector<DetectedMarker>& latestMarkers() const noexcept override {
    return latest_markers_;
  }
  std::uint64_t fitsAttempted() const noexcept override { return fits_attempted_; }
  const CylinderFit& latestFit() const noexcept override { return fit_; }

 private:
  void processFrame(const drivers::CameraFrame& frame);
  Progress fail(StructureFix& fix, const std::string& reason);

  LocalizerConfig config_;
  FrameSource frames_;
  CameraHealth camera_;
  MarkerCollector collector_;
  PoseHistory history_;

  double start_time_ = 0.0;
  bool running_ = false;
  drivers::CameraFrame frame_;
  std::vector<DetectedMarker> latest_markers_;
  std::uint64_t fits_attempted_ = 0;
  CylinderFit fit_;
};

}  // namespace uvms::mission
