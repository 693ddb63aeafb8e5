#include "drivers/vision/camera_model.hpp"

#include <cmath>

namespace uvms::drivers {

Eigen::Isometry3d loadPose(const ConfigNode& node) {
  node.expectOnly({"position", "quaternion", "rpy"});
  const std::vector<double> p = node.getNumbers("position", 3);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() << p[0], p[1], p[2];
  const bool has_quaternion = node.has("quaternion");
  if (has_quaternion == node.has("rpy")) {
    node.fail("give exactly one of 'quaternion' [w, x, y, z] or 'rpy' [roll, pitch, yaw]");
  }
  if (has_quaternion) {
    const std::vector<double> q = node.getNumbers("quaternion", 4);
    const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
    if (std::abs(rotation.norm() - 1.0) > 1e-6) {
      node["quaternion"].fail("quaternion is not unit (norm " + std::to_string(rotation.norm()) +
                              ")");
    }
    pose.linear() = rotation.normalized().toRotationMatrix();
  } else {
    const std::vector<double> rpy = node.getNumbers("rpy", 3);
    pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  return pose;
}

CameraConfig loadCameraConfig(const ConfigNode& node) {
  node.expectOnly({"image", "intrinsics", "distortion", "extrinsic", "tag", "source"});
  CameraConfig config;
  CameraModel& model = config.model;

  const ConfigNode image = node["image"];
  image.expectOnly({"width", "height"});
  model.width = static_cast<int>(image.getInRange("width", 16, 16384));
  model.height = static_cast<int>(image.getInRange("height", 16, 16384));
  if (image.get<double>("width") != model.width || image.get<double>("height") != model.height) {
    image.fail("width and height must be whole numbers of pixels");
  }

  const ConfigNode intrinsics = node["intrinsics"];
  intrinsics.expectOnly({"fx", "fy", "cx", "cy"});
  // A focal length below a pixel or a principal point far outside the image
  // is a units or copy mistake, not a lens.
  const double fx = intrinsics.getInRange("fx", 1.0, 1e6);
  const double fy = intrinsics.getInRange("fy", 1.0, 1e6);
  const double cx = intrinsics.getInRange("cx", -model.width, 2.0 * model.width);
  const double cy = intrinsics.getInRange("cy", -model.height, 2.0 * model.height);
  model.camera_matrix = cv::Matx33d(fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0);

  model.distortion = node.getNumbers("distortion");
  const std::size_t n = model.distortion.size();
  if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    node["distortion"].fail("OpenCV distortion has 4, 5, 8, 12 or 14 coefficients, got " +
                            std::to_string(n));
  }

  model.body_T_camera = loadPose(node["extrinsic"]);

  const ConfigNode tag = node["tag"];
  tag.expectOnly({"family", "size"});
  config.tag_family = tag.get<std::string>("family");
  if (config.tag_family != "tag36h11") {
    tag["family"].fail("unsupported tag family '" + config.tag_family + "' (supported: tag36h11)");
  }
  config.tag_size = tag.getInRange("size", 1e-3, 10.0);

  return config;
}

CameraConfig loadCameraConfig(const std::string& path) {
  return loadCameraConfig(ConfigNode::loadFile(path));
}

}  // namespace uvms::drivers
