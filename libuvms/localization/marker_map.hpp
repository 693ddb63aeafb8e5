#pragma once

// Where the structure's markers are in NED, learned over many images: each
// detection is put in NED with the navigation pose at its image's time
// stamp, and each marker ID keeps its observations; its estimate is the
// range-weighted mean of the observations near their median, so a bad
// frame (a wrong pose from a blurred tag, a navigation jump) does not move
// it. A marker is trusted when enough observations agree closely.

#include <map>
#include <vector>

#include <Eigen/Geometry>

#include "libuvms/config/config_node.hpp"
#include "libuvms/localization/marker_observation.hpp"
#include "libuvms/localization/pose_history.hpp"

namespace uvms {

/// Gates on single detections and the rule for trusting a marker.
struct MarkerMapConfig {
  double min_decision_margin = 30.0;    ///< detections below are ignored
  double max_reprojection_error = 1.5;  ///< [px] detections above are ignored
  double max_range = 8.0;               ///< [m] farther tags give poor poses: ignored
  std::vector<int> known_ids;           ///< IDs on the structure; empty accepts any
  double outlier_distance =
      0.15;                  ///< [m] from the median beyond which an observation is an outlier
  int min_observations = 5;  ///< inliers needed to trust a marker
  double min_inlier_fraction = 0.6;  ///< inliers / observations needed to trust it
  double max_spread = 0.05;          ///< [m] RMS distance of the inliers from the estimate
  int max_observations = 500;        ///< per marker; the oldest are dropped beyond
};

/// Reads the `marker_map` section (every key optional, defaults above).
MarkerMapConfig loadMarkerMapConfig(const ConfigNode& node);

/// The current estimate of one marker.
struct MarkerEstimate {
  int id = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] tag centre in NED
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< unit outward normal (tag z) in NED
  int observations = 0;                                ///< inliers used for the estimate
  int outliers = 0;                                    ///< observations rejected as outliers
  double spread = 0.0;  ///< [m] RMS distance of the inliers from `position`
  bool trusted = false;
};

/// What one add() did with a frame's observations.
struct [[nodiscard]] MarkerMapUpdate {
  bool pose_valid = false;  ///< false: no valid navigation for the frame, nothing added
  int accepted = 0;
  int rejected_quality = 0;  ///< decision margin, reprojection error or non-finite pose
  int rejected_range = 0;
  int rejected_id = 0;  ///< not in known_ids
};

/// Per-ID marker estimates in NED from detections over many frames.
class MarkerMap {
 public:
  /// `body_T_camera` is the camera's optical frame in the vehicle body frame.
  MarkerMap(const MarkerMapConfig& config, const Eigen::Isometry3d& body_T_camera);

  /// Adds one image's observations taken with the body at `world_T_body`.
  /// A non-finite or non-rigid pose rejects the whole frame.
  [[nodiscard]] MarkerMapUpdate add(const Eigen::Isometry3d& world_T_body,
                                    const std::vector<MarkerObservation>& observations);
  /// Same, with the body pose looked up in `history` at the image's `stamp`.
  [[nodiscard]] MarkerMapUpdate add(double stamp, const PoseHistory& history,
                                    const std::vector<MarkerObservation>& observations);

  /// Every marker seen so far, by increasing ID.
  std::vector<MarkerEstimate> estimates() const;
  /// The trusted ones, by increasing ID.
  std::vector<MarkerEstimate> trusted() const;
  int trustedCount() const;
  void clear() { samples_.clear(); }

  const MarkerMapConfig& config() const noexcept { return config_; }

 private:
  struct Sample {
    Eigen::Vector3d position;
    Eigen::Vector3d normal;
    double weight;
  };
  MarkerEstimate estimate(int id, const std::vector<Sample>& samples) const;

  MarkerMapConfig config_;
  Eigen::Isometry3d body_T_camera_;
  std::map<int, std::vector<Sample>> samples_;
};

}  // namespace uvms
