#pragma once

// The calibration of one camera and the markers it looks for: what
// CAMERA.yaml holds (format in README.md, "uvms_localize"). Pixel
// coordinates follow OpenCV: the centre of the top-left pixel is (0, 0).

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// Pinhole intrinsics, OpenCV distortion and the camera's place on the vehicle.
struct CameraModel {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  /// [fx 0 cx; 0 fy cy; 0 0 1] in pixels.
  cv::Matx33d camera_matrix = cv::Matx33d::eye();
  /// OpenCV order k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tx ty]]]]: 4, 5, 8, 12 or 14 values.
  std::vector<double> distortion = std::vector<double>(5, 0.0);
  /// Optical frame (x right, y down, z along the view axis) in the vehicle body frame.
  Eigen::Isometry3d body_T_camera = Eigen::Isometry3d::Identity();
};

/// The content of CAMERA.yaml.
struct CameraConfig {
  CameraModel model;
  std::string tag_family;  ///< "tag36h11" (the only family the stack uses)
  double tag_size = 0.0;   ///< [m] edge of the tag's black border square
};

/// Reads CAMERA.yaml; any missing, unknown, malformed or out-of-range key
/// is a ConfigError naming file, line and key.
CameraConfig loadCameraConfig(const ConfigNode& node);
CameraConfig loadCameraConfig(const std::string& path);

/// Reads a rigid pose `{position: [x, y, z], quaternion: [w, x, y, z]}` or
/// `{position: [...], rpy: [roll, pitch, yaw]}` (URDF convention, fixed axes
/// X then Y then Z) [m, rad]; the quaternion must be unit within 1e-6.
Eigen::Isometry3d loadPose(const ConfigNode& node);

}  // namespace uvms::drivers
