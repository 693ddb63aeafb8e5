// Structure localization: AprilTag detection per frame at the forward
// camera's resolution (800 x 600), our TagDetector (libapriltag + corner
// convention + IPPE pose + reprojection error) against libapriltag's
// detector alone on the same frame; the marker map's estimates; the
// cylinder fit; and the renderer the simulated camera uses.

#include <cmath>
#include <random>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include "drivers/sim/marker_renderer.hpp"
#include "drivers/vision/camera_model.hpp"
#include "drivers/vision/tag_detector.hpp"
#include "libuvms/localization/cylinder_fit.hpp"
#include "libuvms/localization/marker_map.hpp"

namespace {

using uvms::drivers::CameraModel;
using uvms::drivers::MarkedCylinder;

const CameraModel& camera() {
  static const CameraModel model =
      uvms::drivers::loadCameraConfig(UVMS_SOURCE_DIR "/apps/config/camera.yaml").model;
  return model;
}

// Six 0.15 m tags on a 2.5 m cylinder, seen from 2.5 m off its surface
// with blur, noise and contrast loss (the end-to-end test's scene).
MarkedCylinder structure() {
  MarkedCylinder cylinder;
  cylinder.centre = {12.0, -4.0};
  cylinder.radius = 2.5;
  cylinder.reference_depth = 3.0;
  const double f = 2.4;
  cylinder.markers = {{5, f, 0.0, 0.15},          {6, f - 0.3, -0.4, 0.15},
                      {7, f + 0.3, -0.25, 0.15},  {8, f - 0.15, -0.7, 0.15},
                      {9, f + 0.15, -0.55, 0.15}, {10, f + 0.05, -0.9, 0.15}};
  return cylinder;
}

Eigen::Isometry3d cameraPose(const MarkedCylinder& cylinder, double range) {
  const double f = cylinder.markers.front().angle;
  const Eigen::Vector3d outward(std::cos(f), std::sin(f), 0.0);
  const Eigen::Vector3d target(cylinder.centre.x() + cylinder.radius * outward.x(),
                               cylinder.centre.y() + cylinder.radius * outward.y(), 3.4);
  const Eigen::Vector3d eye = target + range * outward;
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = eye;
  return pose;
}

const cv::Mat& frame() {
  static const cv::Mat image = [] {
    uvms::drivers::RenderOptions options;
    options.blur_sigma = 0.7;
    options.noise_sigma = 2.0;
    options.attenuation = 0.08;
    uvms::drivers::MarkerRenderer renderer(camera(), structure(), options);
    cv::Mat rendered;
    renderer.render(cameraPose(structure(), 2.5), rendered);
    return rendered;
  }();
  return image;
}

// Argument: quad_decimate x 10.
void BM_AprilTagRaw(benchmark::State& state) {
  const cv::Mat& image = frame();
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(detector, family, 1);
  detector->nthreads = 1;
  detector->quad_decimate = static_cast<float>(state.range(0) / 10.0);
  image_u8_t wrapped{image.cols, image.rows, static_cast<int32_t>(image.step), image.data};
  int found = 0;
  for (auto _ : state) {
    zarray_t* detections = apriltag_detector_detect(detector, &wrapped);
    found = zarray_size(detections);
    apriltag_detections_destroy(detections);
  }
  state.counters["tags"] = found;
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
}
BENCHMARK(BM_AprilTagRaw)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_TagDetector(benchmark::State& state) {
  const cv::Mat& image = frame();
  uvms::drivers::TagDetectorConfig config;
  config.quad_decimate = state.range(0) / 10.0;
  uvms::drivers::TagDetector detector(camera(), 0.15, config);
  std::vector<uvms::drivers::TagDetection> detections;
  for (auto _ : state) {
    detector.detect(image, detections);
    benchmark::DoNotOptimize(detections.data());
  }
  state.counters["tags"] = static_cast<double>(detections.size());
}
BENCHMARK(BM_TagDetector)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

// What TagDetector adds to libapriltag, alone: the IPPE pose (both
// solutions and their reprojection errors) of the frame's six tags.
void BM_TagPoses(benchmark::State& state) {
  uvms::drivers::TagDetector detector(camera(), 0.15);
  const std::vector<uvms::drivers::TagDetection> detections = detector.detect(frame());
  const std::vector<cv::Point3d> object = {
      {-0.075, 0.075, 0.0}, {0.075, 0.075, 0.0}, {0.075, -0.075, 0.0}, {-0.075, -0.075, 0.0}};
  std::vector<cv::Point2d> corners(4);
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<double> errors;
  for (auto _ : state) {
    for (const auto& detection : detections) {
      for (std::size_t k = 0; k < 4; ++k) {
        corners[k] = {detection.corners[k].x(), detection.corners[k].y()};
      }
      cv::solvePnPGeneric(object, corners, camera().camera_matrix, camera().distortion, rvecs,
                          tvecs, false, cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(),
                          errors);
      benchmark::DoNotOptimize(errors.data());
    }
  }
  state.counters["tags"] = static_cast<double>(detections.size());
}
BENCHMARK(BM_TagPoses)->Unit(benchmark::kMicrosecond);

std::vector<uvms::MarkerEstimate> noisyMarkers(int count, double radius, bool outlier) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<uvms::MarkerEstimate> markers;
  for (int i = 0; i < count; ++i) {
    const double a = 2.4 + 0.6 * (i - 0.5 * (count - 1)) / count;
    const double r = radius + noise(rng) + (outlier && i == 1 ? 0.4 : 0.0);
    uvms::MarkerEstimate marker;
    marker.id = i;
    marker.position << 12.0 + r * std::cos(a), -4.0 + r * std::sin(a), 3.0 + 0.1 * i;
    marker.trusted = true;
    markers.push_back(marker);
  }
  return markers;
}

// Arguments: markers, with one outlier (1) or not (0).
void BM_CylinderFit(benchmark::State& state) {
  const auto markers = noisyMarkers(static_cast<int>(state.range(0)), 2.5, state.range(1) != 0);
  uvms::CylinderFitConfig config;
  config.radius = 2.5;
  for (auto _ : state) {
    const uvms::CylinderFit fit = uvms::fitCylinder(markers, config);
    benchmark::DoNotOptimize(fit.centre);
  }
}
BENCHMARK(BM_CylinderFit)
    ->Args({3, 0})
    ->Args({6, 0})
    ->Args({6, 1})
    ->Args({12, 0})
    ->Unit(benchmark::kMicrosecond);

// Six markers with `range(0)` observations each.
void BM_MarkerMapEstimates(benchmark::State& state) {
  uvms::MarkerMapConfig config;
  config.max_observations = static_cast<int>(state.range(0));
  uvms::MarkerMap map(config, camera().body_T_camera);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int k = 0; k < state.range(0); ++k) {
    std::vector<uvms::MarkerObservation> observations;
    for (int id = 0; id < 6; ++id) {
      uvms::MarkerObservation observation;
      observation.id = id;
      observation.camera_T_marker.translation() << 0.3 * id + noise(rng), noise(rng),
          2.5 + noise(rng);
      observation.decision_margin = 100.0;
      observation.reprojection_error = 0.2;
      observations.push_back(observation);
    }
    if (!map.add(Eigen::Isometry3d::Identity(), observations).pose_valid) {
      state.SkipWithError("the map refused the frame's pose");
      return;
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(map.trusted());
  }
}
BENCHMARK(BM_MarkerMapEstimates)->Arg(50)->Arg(500)->Unit(benchmark::kMicrosecond);

// Argument: supersampling per axis on the tags.
void BM_RenderFrame(benchmark::State& state) {
  uvms::drivers::RenderOptions options;
  options.blur_sigma = 0.7;
  options.noise_sigma = 2.0;
  options.attenuation = 0.08;
  options.supersampling = static_cast<int>(state.range(0));
  uvms::drivers::MarkerRenderer renderer(camera(), structure(), options);
  const Eigen::Isometry3d pose = cameraPose(structure(), 2.5);
  cv::Mat image;
  for (auto _ : state) {
    renderer.render(pose, image);
    benchmark::DoNotOptimize(image.data);
  }
}
BENCHMARK(BM_RenderFrame)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
