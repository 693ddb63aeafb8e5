#pragma once

// The first half of structure localization, shared by the mission's
// CameraStructureLocalizer and uvms_localize: the AprilTags of each image
// are detected and added to the marker map with the body pose of the
// image's exposure (from the pose history, or given). The second half is
// the cylinder fit over the map's estimates (libuvms/localization).

#include <vector>

#include <opencv2/core/mat.hpp>

#include "drivers/vision/tag_detector.hpp"
#include "libuvms/localization/marker_map.hpp"
#include "libuvms/localization/pose_history.hpp"
#include "mission/runtime/localizer_config.hpp"

namespace uvms::mission {

/// Detection into the marker map, with running totals for reports.
class MarkerCollector {
 public:
  /// Throws std::invalid_argument on a bad camera or detector configuration.
  explicit MarkerCollector(const LocalizerConfig& config);

  /// Detects the tags of `image` and adds them with the pose `history` has
  /// at `stamp` [s] (nothing is added when it has none).
  MarkerMapUpdate add(const cv::Mat& image, double stamp, const PoseHistory& history);
  /// Same, with the body pose of the exposure given.
  MarkerMapUpdate add(const cv::Mat& image, const Eigen::Isometry3d& world_T_body);
  /// Forgets every marker and resets the totals.
  void clear();

  /// The detections of the last image (camera frame).
  const std::vector<drivers::TagDetection>& detections() const noexcept { return detections_; }
  const MarkerMap& map() const noexcept { return map_; }
  int images() const noexcept { return images_; }
  int detectionsTotal() const noexcept { return detections_total_; }
  int acceptedTotal() const noexcept { return accepted_total_; }

 private:
  void detect(const cv::Mat& image);
  MarkerMapUpdate count(const MarkerMapUpdate& update);

  drivers::TagDetector detector_;
  MarkerMap map_;
  std::vector<drivers::TagDetection> detections_;
  std::vector<MarkerObservation> observations_;
  int images_ = 0;
  int detections_total_ = 0;
  int accepted_total_ = 0;
};

}  // namespace uvms::mission
