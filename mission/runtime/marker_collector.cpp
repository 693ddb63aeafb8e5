#include "mission/runtime/marker_collector.hpp"

namespace uvms::mission {

MarkerCollector::MarkerCollector(const LocalizerConfig& config)
    : detector_(config.camera.model, config.camera.tag_size, config.detector),
      map_(config.marker_map, config.camera.model.body_T_camera) {}

void MarkerCollector::detect(const cv::Mat& image) {
  detector_.detect(image, detections_);
  observations_.clear();
  for (const drivers::TagDetection& detection : detections_) {
    observations_.push_back(drivers::toObservation(detection));
  }
}

MarkerMapUpdate MarkerCollector::count(const MarkerMapUpdate& update) {
  ++images_;
  detections_total_ += static_cast<int>(detections_.size());
  accepted_total_ += update.accepted;
  return update;
}

MarkerMapUpdate MarkerCollector::add(const cv::Mat& image, double stamp,
                                     const PoseHistory& history) {
  detect(image);
  return count(map_.add(stamp, history, observations_));
}

MarkerMapUpdate MarkerCollector::add(const cv::Mat& image, const Eigen::Isometry3d& world_T_body) {
  detect(image);
  return count(map_.add(world_T_body, observations_));
}

void MarkerCollector::clear() {
  map_.clear();
  images_ = 0;
  detections_total_ = 0;
  accepted_total_ = 0;
}

}  // namespace uvms::mission
