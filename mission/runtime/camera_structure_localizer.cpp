#include "mission/runtime/camera_structure_localizer.hpp"

#include <sstream>
#include <utility>

namespace uvms::mission {
namespace {

// Navigation comes at the control rate (100 Hz): 4 s of it covers the
// latency of any frame still worth using. A gap of 0.5 s is a navigation
// dropout, across which a pose must not be interpolated.
constexpr std::size_t kPoseHistoryCapacity = 400;
constexpr double kPoseHistoryMaxGap = 0.5;

}  // namespace

CameraStructureLocalizer::CameraStructureLocalizer(const LocalizerConfig& config,
                                                   FrameSource frames,
                                                   CameraHealth::NewestFrame newest_frame,
                                                   double frame_timeout, const Clock& clock)
    : config_(config),
      frames_(std::move(frames)),
      camera_(frame_timeout, clock, std::move(newest_frame)),
      collector_(config),
      history_(kPoseHistoryCapacity, kPoseHistoryMaxGap) {}

bool CameraStructureLocalizer::recordPose(double stamp,
                                          const Eigen::Isometry3d& world_T_body) noexcept {
  return history_.push(stamp, world_T_body);
}

void CameraStructureLocalizer::start(double now) {
  collector_.clear();
  start_time_ = now;
  running_ = true;
  fits_attempted_ = 0;
  latest_markers_.clear();
  fit_ = CylinderFit{};
}

void CameraStructureLocalizer::processFrame(const drivers::CameraFrame& frame) {
  const MarkerMapUpdate update = collector_.add(frame.image, frame.stamp, history_);
  latest_markers_.clear();
  Eigen::Isometry3d world_T_body;
  if (update.pose_valid && history_.poseAt(frame.stamp, world_T_body)) {
    const Eigen::Isometry3d world_T_camera = world_T_body * config_.camera.model.body_T_camera;
    for (const drivers::TagDetection& detection : collector_.detections()) {
      latest_markers_.push_back(
          {detection.id, world_T_camera * detection.camera_T_marker.translation()});
    }
  }
}

Progress CameraStructureLocalizer::fail(StructureFix& fix, const std::string& reason) {
  running_ = false;
  fix = StructureFix{};
  std::ostringstream text;
  text << reason << " (" << collector_.images() << " frames, " << collector_.detectionsTotal()
       << " detections, " << collector_.acceptedTotal() << " accepted, "
       << collector_.map().trustedCount() << " trusted markers)";
  fix.failure = text.str();
  return Progress::kFailed;
}

Progress CameraStructureLocalizer::poll(double now, StructureFix& fix) {
  if (!running_) {
    return fail(fix, "localization was not started");
  }
  if (frames_(frame_) && frame_.stamp >= start_time_) {
    processFrame(frame_);
  }
  if (camera_.silent(start_time_, now)) {
    return fail(fix, camera_.silenceReason(start_time_, now));
  }
  const double elapsed = now - start_time_;
  const CollectionConfig& collection = config_.collection;
  if (elapsed >= collection.min_duration &&
      collector_.map().trustedCount() >= collection.min_trusted_markers) {
    ++fits_attempted_;
    fit_ = fitCylinder(collector_.map().estimates(), config_.cylinder);
    if (fit_.ok()) {
      const StructureSetpoints setpoints = generateSetpoints(fit_, config_.setpoints);
      running_ = false;
      fix.attach = setpoints.attach;
      fix.probes = setpoints.probes;
      fix.failure.clear();
      return Progress::kSucceeded;
    }
  }
  if (elapsed >= collection.max_duration) {
    return fail(fix, fits_attempted_ > 0
                         ? "no acceptable cylinder fit: " + fit_.message
                         : "too few trusted markers for a fit (need " +
                               std::to_string(collection.min_trusted_markers) + ")");
  }
  return Progress::kRunning;
}

}  // namespace uvms::mission
