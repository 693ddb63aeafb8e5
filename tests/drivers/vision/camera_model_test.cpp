#include "drivers/vision/camera_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/data.hpp"
#include "tests/drivers/vision/rendered_scene.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms::drivers {
namespace {

// apps/config/camera.yaml must describe the camera of the URDF and of the
// Stonefish scenario: 800 x 600, 65 deg horizontal field of view.
TEST(CameraConfig, RepositoryCameraMatchesTheUrdfAndTheScenario) {
  const CameraConfig config = loadCameraConfig(testing::cameraYamlPath());
  EXPECT_EQ(config.model.width, 800);
  EXPECT_EQ(config.model.height, 600);
  const double fx = config.model.camera_matrix(0, 0);
  EXPECT_NEAR(2.0 * std::atan(400.0 / fx), 65.0 * M_PI / 180.0, 1e-9);
  EXPECT_DOUBLE_EQ(config.model.camera_matrix(1, 1), fx);
  EXPECT_EQ(config.tag_family, "tag36h11");

  const Model& model = testing::girona1000();
  Data data(model);
  forwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq));
  const Eigen::Isometry3d& urdf_camera =
      data.oMf[static_cast<std::size_t>(model.roleFrame("camera"))];
  EXPECT_TRUE(config.model.body_T_camera.isApprox(urdf_camera, 1e-12))
      << config.model.body_T_camera.matrix() << "\nvs URDF\n"
      << urdf_camera.matrix();
  // The optical axis looks forward, image x to starboard, image y down.
  EXPECT_TRUE(config.model.body_T_camera.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(config.model.body_T_camera.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

constexpr const char* kValid =
    "image: {width: 640, height: 480}\n"
    "intrinsics: {fx: 500, fy: 501, cx: 320, cy: 240}\n"
    "distortion: [0.1, -0.05, 0.001, 0.002, 0.01]\n"
    "extrinsic: {position: [0.1, 0.2, 0.3], quaternion: [0.7071067811865476, 0, 0, "
    "0.7071067811865476]}\n"
    "tag: {family: tag36h11, size: 0.2}\n"
    "source: {type: opencv, api: v4l2, uri: /dev/video0, rate: 10}\n";

TEST(CameraConfig, ReadsEveryField) {
  const CameraConfig config = loadCameraConfig(ConfigNode::parse(kValid, "CAMERA.yaml"));
  EXPECT_EQ(config.model.width, 640);
  EXPECT_DOUBLE_EQ(config.model.camera_matrix(1, 1), 501.0);
  EXPECT_DOUBLE_EQ(config.model.camera_matrix(0, 2), 320.0);
  EXPECT_EQ(config.model.distortion, (std::vector<double>{0.1, -0.05, 0.001, 0.002, 0.01}));
  EXPECT_TRUE(config.model.body_T_camera.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  // 90 deg about z: x -> y.
  EXPECT_TRUE((config.model.body_T_camera.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_DOUBLE_EQ(config.tag_size, 0.2);
}

void expectError(const std::string& text, const std::string& where, const std::string& what) {
  try {
    loadCameraConfig(ConfigNode::parse(text, "CAMERA.yaml"));
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(CameraConfig, BadFilesNameTheLineAndKey) {
  expectError(replaced("[0.1, -0.05, 0.001, 0.002, 0.01]", "[0.1, -0.05, 0.001]"),
              "CAMERA.yaml:3:", "4, 5, 8, 12 or 14");
  expectError(replaced("0.7071067811865476, 0, 0, 0.7071067811865476", "1, 0, 0, 1"),
              "CAMERA.yaml:4:", "not unit");
  expectError(replaced("quaternion: [0.7071067811865476, 0, 0, 0.7071067811865476]",
                       "rpy: [0, 0, 1], quaternion: [1, 0, 0, 0]"),
              "CAMERA.yaml:4:", "exactly one");
  expectError(replaced("tag36h11", "tag25h9"), "CAMERA.yaml:5:", "unsupported tag family");
  expectError(replaced("size: 0.2", "size: -0.2"), "CAMERA.yaml:5:", "tag.size");
  expectError(replaced("fy: 501", "fy: .nan"), "CAMERA.yaml:2:", "intrinsics.fy");
  expectError(replaced("width: 640", "width: 640.5"), "CAMERA.yaml:1:", "whole numbers");
  // The source section is drivers/camera's (camera_source_config_test.cpp);
  // its key is still checked here.
  expectError(replaced("source:", "sorce:"), "CAMERA.yaml:", "sorce");
  expectError(replaced("intrinsics", "intrinsic"), "CAMERA.yaml:", "intrinsic");
}

}  // namespace
}  // namespace uvms::drivers
