// End to end: a rendered dive past the structure is written as a recording
// (images + FRAMES.csv + CAMERA.yaml), uvms_localize runs on it, and its JSON
// must put the cylinder where it is and the setpoints on its surface.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "drivers/sim/marker_renderer.hpp"
#include "drivers/vision/frame_recording.hpp"
#include "tests/drivers/vision/rendered_scene.hpp"

namespace uvms {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out;
  std::string err;
  YAML::Node json;  // JSON is YAML: yaml-cpp parses the output
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class UvmsLocalizeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::path(::testing::TempDir()) /
                 ("uvms_localize_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  Outcome localize(const std::string& arguments) {
    const fs::path out = directory_ / "out.json";
    const fs::path err = directory_ / "err.txt";
    const std::string command =
        std::string(UVMS_LOCALIZE) + " " + arguments + " > " + out.string() + " 2> " + err.string();
    const int raw = std::system(command.c_str());
    Outcome run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err), {}};
    if (!run.out.empty()) {
      run.json = YAML::Load(run.out);
    }
    return run;
  }

  // A dive that sweeps past the structure from 4 m to 1.8 m off its surface,
  // the camera always on the markers; the navigation written to FRAMES.csv
  // carries noise (1 cm, 0.2 deg), the images are rendered from the truth.
  fs::path record(const drivers::MarkedCylinder& structure, const drivers::CameraModel& camera,
                  int count) {
    const fs::path recording = directory_ / "recording";
    drivers::FrameRecordingWriter writer(recording.string());
    drivers::RenderOptions options;
    options.blur_sigma = 0.7;
    options.noise_sigma = 2.0;
    options.attenuation = 0.08;
    options.seed = 17;
    drivers::MarkerRenderer renderer(camera, structure, options);
    std::mt19937 rng(23);
    std::normal_distribution<double> position_noise(0.0, 0.01);
    std::normal_distribution<double> angle_noise(0.0, 0.2 * M_PI / 180.0);
    const double facing = structure.markers.front().angle;
    const Eigen::Vector3d axis(structure.centre.x(), structure.centre.y(),
                               structure.reference_depth + 0.3);
    cv::Mat image;
    for (int k = 0; k < count; ++k) {
      const double s = static_cast<double>(k) / (count - 1);
      const double range = 4.0 - 2.2 * s;
      const double sweep = 0.25 * std::sin(2.0 * M_PI * s);  // [rad] around the axis
      const double heading = facing + sweep;
      const Eigen::Vector3d outward(std::cos(heading), std::sin(heading), 0.0);
      Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
      // Vehicle x forward towards the axis, level; camera 0.136 m below base_link.
      body.linear() =
          Eigen::AngleAxisd(std::atan2(-outward.y(), -outward.x()), Eigen::Vector3d::UnitZ())
              .toRotationMatrix();
      body.translation() = axis + (structure.radius + range) * outward;
      body.translation().z() = structure.reference_depth + 0.25 - 0.136;
      renderer.render(body * camera.body_T_camera, image);
      Eigen::Isometry3d navigation = body;
      navigation.translation() +=
          Eigen::Vector3d(position_noise(rng), position_noise(rng), position_noise(rng));
      navigation.linear() =
          Eigen::AngleAxisd(angle_noise(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
          body.linear();
      writer.write(image, 0.1 * k, navigation);
    }
    return recording / "FRAMES.csv";
  }

  fs::path writeFile(const std::string& name, const std::string& text) {
    const fs::path path = directory_ / name;
    std::ofstream(path) << text;
    return path;
  }

  // The repository's localization.yaml with another radius.
  fs::path configWithRadius(double radius) {
    std::string text = slurp(fs::path(UVMS_SOURCE_DIR) / "apps/config/localization.yaml");
    const std::string from = "radius: 4.5";
    text.replace(text.find(from), from.size(), "radius: " + std::to_string(radius));
    return writeFile("localization.yaml", text);
  }

  fs::path directory_;
};

Eigen::Vector3d vector3(const YAML::Node& node) {
  return {node[0].as<double>(), node[1].as<double>(), node[2].as<double>()};
}

void expectOnReducedSurface(const YAML::Node& pose, const drivers::MarkedCylinder& truth,
                            double inset, double expected_depth) {
  const Eigen::Vector3d p = vector3(pose["position"]);
  const Eigen::Vector2d radial = p.head<2>() - truth.centre;
  EXPECT_NEAR(radial.norm(), truth.radius - inset, 0.03);
  EXPECT_NEAR(p.z(), expected_depth, 0.02);
  const YAML::Node q = pose["quaternion"];
  const Eigen::Quaterniond rotation(q[0].as<double>(), q[1].as<double>(), q[2].as<double>(),
                                    q[3].as<double>());
  // Tool z along the inward normal, within a degree.
  const Eigen::Vector3d inward(-radial.x(), -radial.y(), 0.0);
  EXPECT_GT((rotation * Eigen::Vector3d::UnitZ()).dot(inward.normalized()), std::cos(M_PI / 180.0));
}

// Six markers over 1.6 m of a 2.5 m cylinder, seen through a distorted lens
// described in a CAMERA.yaml of the README's format.
TEST_F(UvmsLocalizeTest, LocalizesARenderedDive) {
  drivers::MarkedCylinder structure;
  structure.centre = {12.0, -4.0};
  structure.radius = 2.5;
  structure.reference_depth = 3.0;
  const double facing = 2.4;  // the markers face north-west-ish
  structure.markers = {{5, facing, 0.0, 0.15},          {6, facing - 0.3, -0.4, 0.15},
                       {7, facing + 0.3, -0.25, 0.15},  {8, facing - 0.15, -0.7, 0.15},
                       {9, facing + 0.15, -0.55, 0.15}, {10, facing + 0.05, -0.9, 0.15}};
  const fs::path camera_yaml =
      writeFile("CAMERA.yaml",
                "image: {width: 800, height: 600}\n"
                "intrinsics: {fx: 627.874, fy: 627.874, cx: 399.5, cy: 299.5}\n"
                "distortion: [-0.08, 0.015, 0.0005, -0.0008, 0.0]\n"
                "extrinsic:\n"
                "  position: [0.5, 0.0, 0.136]\n"
                "  rpy: [1.5707963267948966, 0.0, 1.5707963267948966]\n"
                "tag: {family: tag36h11, size: 0.15}\n");
  const drivers::CameraModel camera = drivers::loadCameraConfig(camera_yaml.string()).model;
  const fs::path frames = record(structure, camera, 30);

  const Outcome run = localize("--camera " + camera_yaml.string() + " --frames " + frames.string() +
                               " --config " + configWithRadius(2.5).string());
  ASSERT_EQ(run.status, 0) << run.err << run.out;
  const YAML::Node& json = run.json;
  EXPECT_EQ(json["status"].as<std::string>(), "ok");
  EXPECT_EQ(json["frames"].as<int>(), 30);
  EXPECT_EQ(json["trusted_markers"].as<int>(), 6);
  ASSERT_EQ(json["markers"].size(), 6u);
  for (const YAML::Node& marker : json["markers"]) {
    const int id = marker["id"].as<int>();
    const auto& truth = *std::find_if(structure.markers.begin(), structure.markers.end(),
                                      [&](const drivers::CylinderMarker& m) { return m.id == id; });
    const Eigen::Vector3d expected = drivers::markerPose(structure, truth).translation();
    EXPECT_LT((vector3(marker["position"]) - expected).norm(), 0.05) << "marker " << id;
    EXPECT_GE(marker["observations"].as<int>(), 5);
  }

  const YAML::Node cylinder = json["cylinder"];
  const Eigen::Vector2d centre(cylinder["centre"][0].as<double>(),
                               cylinder["centre"][1].as<double>());
  EXPECT_LT((centre - structure.centre).norm(), 0.03) << centre.transpose();
  EXPECT_DOUBLE_EQ(cylinder["radius"].as<double>(), 2.5);
  EXPECT_EQ(cylinder["reference_id"].as<int>(), 5);  // the topmost marker
  EXPECT_NEAR(cylinder["top_depth"].as<double>(), 3.0, 0.02);
  EXPECT_NEAR(cylinder["reference_angle"].as<double>(), facing, 0.02);
  EXPECT_LT(cylinder["residual_rms"].as<double>(), 0.02);
  const double variance =
      cylinder["covariance"][0][0].as<double>() + cylinder["covariance"][1][1].as<double>();
  EXPECT_GT(variance, 0.0);
  EXPECT_LT(std::sqrt(variance), 0.03);

  // apps/config/localization.yaml: attach at (0, -0.6) 2 cm in, six probes 1 cm in.
  expectOnReducedSurface(json["attach"], structure, 0.02, 3.6);
  ASSERT_EQ(json["probes"].size(), 6u);
  const double heights[] = {-0.45, -0.60, -0.75, -0.75, -0.60, -0.45};
  for (std::size_t i = 0; i < 6; ++i) {
    expectOnReducedSurface(json["probes"][i], structure, 0.01, 3.0 - heights[i]);
  }
}

TEST_F(UvmsLocalizeTest, TwoMarkersAreAFailureWithTheReason) {
  drivers::MarkedCylinder structure;
  structure.centre = {5.0, 0.0};
  structure.radius = 4.5;
  structure.reference_depth = 2.0;
  structure.markers = {{1, M_PI, 0.0, 0.15}, {2, M_PI + 0.1, -0.3, 0.15}};
  const drivers::CameraModel camera = testing::forwardCamera(false);
  const fs::path frames = record(structure, camera, 8);
  const Outcome run =
      localize("--camera " + testing::cameraYamlPath() + " --frames " + frames.string());
  ASSERT_EQ(run.status, 3) << run.err << run.out;
  EXPECT_EQ(run.json["status"].as<std::string>(), "failed");
  EXPECT_EQ(run.json["failure"]["reason"].as<std::string>(), "too_few_markers");
  EXPECT_EQ(run.json["trusted_markers"].as<int>(), 2);
  EXPECT_FALSE(run.json["cylinder"]);
  EXPECT_FALSE(run.json["attach"]);
}

TEST_F(UvmsLocalizeTest, BadInputsNameTheFileAndLine) {
  const cv::Mat image(600, 800, CV_8UC1, cv::Scalar(40));
  drivers::FrameRecordingWriter writer((directory_ / "rec").string());
  writer.write(image, 0.0, Eigen::Isometry3d::Identity());
  writer.write(image, 0.1, Eigen::Isometry3d::Identity());
  const std::string camera = " --camera " + testing::cameraYamlPath();
  const std::string csv = writer.csvPath();
  std::string rows = slurp(csv);

  // NaN navigation on the second frame (line 3).
  std::string nan_rows = rows;
  nan_rows.replace(nan_rows.rfind(",0,0,0,1,0,0,0"), 14, ",0,nan,0,1,0,0,0");
  std::ofstream(csv) << nan_rows;
  Outcome run = localize(camera + " --frames " + csv);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("FRAMES.csv:3: y: 'nan' is not finite"), std::string::npos) << run.err;

  // A missing image.
  std::ofstream(csv) << rows + "missing.png,0.2,0,0,0,1,0,0,0\n";
  run = localize(camera + " --frames " + csv);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("FRAMES.csv:4: cannot read image"), std::string::npos) << run.err;

  // A misspelled key in the configuration.
  const fs::path config =
      writeFile("bad.yaml", slurp(fs::path(UVMS_SOURCE_DIR) / "apps/config/localization.yaml") +
                                "setpoint: {}\n");
  run = localize(camera + " --frames " + csv + " --config " + config.string());
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("bad.yaml:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("setpoint"), std::string::npos) << run.err;

  // A CAMERA.yaml whose image size is not a number.
  const fs::path bad_camera =
      writeFile("CAMERA.yaml",
                "image: {width: wide, height: 600}\nintrinsics: {fx: 1, fy: 1, cx: 0, cy: 0}\n");
  run = localize("--camera " + bad_camera.string() + " --frames " + csv);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("CAMERA.yaml:1:"), std::string::npos) << run.err;

  run = localize("--frames " + csv);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--camera"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace uvms
