// CAMERA.yaml (drivers/vision/camera_model.hpp), the camera calibration
// uvms_localize and the mission read: the input parsed by ConfigNode and
// read by loadCameraConfig, whose documented rejection is a ConfigError
// naming the source. Invariants: an accepted calibration has a positive
// image size, positive focal lengths, a distortion vector of one of
// OpenCV's lengths (4, 5, 8, 12, 14), finite coefficients, a positive tag
// size and a rigid body_T_camera.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/vision/camera_model.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms;

constexpr const char* kSource = "fuzz_CAMERA.yaml";

void checkCamera(const drivers::CameraConfig& camera) {
  const drivers::CameraModel& model = camera.model;
  UVMS_FUZZ_CHECK(model.width > 0 && model.height > 0);
  UVMS_FUZZ_CHECK(model.camera_matrix(0, 0) > 0.0 && model.camera_matrix(1, 1) > 0.0);
  const std::size_t n = model.distortion.size();
  UVMS_FUZZ_CHECK(n == 4 || n == 5 || n == 8 || n == 12 || n == 14);
  for (const double k : model.distortion) {
    UVMS_FUZZ_CHECK(std::isfinite(k));
  }
  UVMS_FUZZ_CHECK(std::isfinite(camera.tag_size) && camera.tag_size > 0.0);
  const Eigen::Matrix3d r = model.body_T_camera.linear();
  UVMS_FUZZ_CHECK(model.body_T_camera.matrix().allFinite());
  UVMS_FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    checkCamera(drivers::loadCameraConfig(ConfigNode::parse(text, kSource)));
  } catch (const ConfigError& error) {
    UVMS_FUZZ_CHECK(std::string(error.what()).rfind(kSource, 0) == 0);
  }
  return 0;
}
