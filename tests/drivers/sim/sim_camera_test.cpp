#include "drivers/sim/sim_camera.hpp"

#include <atomic>
#include <map>
#include <thread>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "drivers/sim/simulator.hpp"
#include "tests/drivers/sim/sim_test_support.hpp"

namespace uvms::drivers::sim {
namespace {

using testing::defaultPlant;
using testing::model;

// libapriltag's detections, id -> corners as it reports them.
std::map<int, std::array<Eigen::Vector2d, 4>> detect(const cv::Mat& image) {
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = 1.0f;
  detector->nthreads = 1;
  image_u8_t wrapped{image.cols, image.rows, static_cast<int32_t>(image.step), image.data};
  zarray_t* detections = apriltag_detector_detect(detector, &wrapped);
  std::map<int, std::array<Eigen::Vector2d, 4>> result;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(detections, i, &d);
    for (int k = 0; k < 4; ++k) {
      result[d->id][static_cast<std::size_t>(k)] = {d->p[k][0], d->p[k][1]};
    }
  }
  apriltag_detections_destroy(detections);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return result;
}

// Where OpenCV's own projection puts a marker's four border corners for a
// camera at `world_T_camera`.
std::vector<cv::Point2d> projectCorners(const CameraModel& camera, const MarkedCylinder& structure,
                                        const CylinderMarker& marker,
                                        const Eigen::Isometry3d& world_T_camera) {
  const Eigen::Isometry3d tag = markerPose(structure, marker);
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  std::vector<cv::Point3d> points;
  const double h = 0.5 * marker.size;
  for (const auto& c : {Eigen::Vector2d(-h, h), Eigen::Vector2d(h, h), Eigen::Vector2d(h, -h),
                        Eigen::Vector2d(-h, -h)}) {
    const Eigen::Vector3d p = camera_T_world * (tag * Eigen::Vector3d(c.x(), c.y(), 0.0));
    points.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(camera.camera_matrix),
                    camera.distortion, pixels);
  return pixels;
}

// The vehicle placed so that its camera faces marker `index` head-on from
// `range` metres, 0.1 m off its axis.
Scenario facing(int index, double range) {
  Scenario s = testing::quietScenario();
  s.camera.blur_sigma = 0.6;
  s.camera.noise_sigma = 2.0;
  const CylinderMarker& marker = s.structure.markers[static_cast<std::size_t>(index)];
  const Eigen::Isometry3d tag = markerPose(s.structure, marker);
  const Eigen::Vector3d normal = tag.linear().col(2);
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear().col(2) = -normal;
  camera.linear().col(1) = Eigen::Vector3d::UnitZ();
  camera.linear().col(0) = camera.linear().col(1).cross(camera.linear().col(2));
  camera.translation() = tag.translation() + range * normal + 0.1 * camera.linear().col(0);
  s.initial_pose = camera * defaultPlant().camera.body_T_camera.inverse();
  return s;
}

// The simulated camera's image of a tag at a known pose is detected by
// libapriltag, with the right code, at the corners OpenCV projects (a
// pixel or so). libapriltag 3.3 puts pixel centres at +0.5, OpenCV at 0.
TEST(SimCamera, TagAtAKnownPoseIsDetectedWhereItShouldBe) {
  for (const double range : {1.5, 3.0}) {
    SCOPED_TRACE("range " + std::to_string(range));
    const Scenario s = facing(1, range);
    Simulator sim(model(), defaultPlant(), s);
    CameraFrame frame;
    ASSERT_TRUE(sim.camera().tryGrab(frame));  // exposed at t = 0
    EXPECT_EQ(frame.stamp, 0.0);
    ASSERT_EQ(frame.image.type(), CV_8UC1);
    ASSERT_EQ(frame.image.cols, defaultPlant().camera.width);

    const Eigen::Isometry3d world_T_camera =
        sim.plant().data().oMf[0] * defaultPlant().camera.body_T_camera;
    const auto detected = detect(frame.image);
    const CylinderMarker& marker = s.structure.markers[1];
    ASSERT_EQ(detected.count(marker.id), 1u);
    const auto truth = projectCorners(defaultPlant().camera, s.structure, marker, world_T_camera);
    for (const Eigen::Vector2d& corner : detected.at(marker.id)) {
      double nearest = 1e9;
      for (const cv::Point2d& p : truth) {
        nearest = std::min(nearest, (corner - Eigen::Vector2d(p.x + 0.5, p.y + 0.5)).norm());
      }
      EXPECT_LT(nearest, 1.0) << corner.transpose();
    }
  }
}

// From the default scenario's start, with its water and sensor noise, the
// camera sees all three markers of the pilot structure.
TEST(SimCamera, DefaultScenarioShowsEveryMarker) {
  Simulator sim(model(), defaultPlant(), testing::defaultScenario());
  CameraFrame frame;
  ASSERT_TRUE(sim.camera().tryGrab(frame));
  const auto detected = detect(frame.image);
  for (const CylinderMarker& marker : sim.scenario().structure.markers) {
    EXPECT_EQ(detected.count(marker.id), 1u) << "marker " << marker.id;
  }
}

TEST(SimCamera, DeliversEachExposureOnceAtTheCameraRate) {
  Simulator sim(model(), defaultPlant(), testing::quietScenario());
  CameraFrame frame;
  EXPECT_TRUE(sim.camera().tryGrab(frame));
  EXPECT_FALSE(sim.camera().tryGrab(frame));  // nothing new yet
  sim.step(0.05);
  EXPECT_FALSE(sim.camera().tryGrab(frame));
  sim.step(0.05);
  ASSERT_TRUE(sim.camera().tryGrab(frame));
  EXPECT_NEAR(frame.stamp, 1.0 / defaultPlant().camera_rate, 1e-9);
  // Frames a slow consumer misses are skipped: it gets the newest.
  sim.step(0.35);
  ASSERT_TRUE(sim.camera().tryGrab(frame));
  EXPECT_NEAR(frame.stamp, 0.4, 1e-9);
  EXPECT_EQ(sim.camera().exposures(), 5u);
}

// The newest exposure's time is known without grabbing (nothing rendered),
// and stays where it was once the camera's link is lost.
TEST(SimCamera, NewestExposureIsKnownWithoutGrabbingAndStopsWithADropout) {
  Scenario scenario = testing::quietScenario();
  Fault dropout;
  dropout.type = FaultType::kDropout;
  dropout.device = SimDevice::kCamera;
  dropout.start = 0.25;
  scenario.faults.push_back(dropout);
  Simulator sim(model(), defaultPlant(), scenario);
  EXPECT_DOUBLE_EQ(sim.camera().newestExposure(), 0.0);
  sim.step(0.25);
  EXPECT_NEAR(sim.camera().newestExposure(), 0.2, 1e-9);
  sim.step(0.3);
  EXPECT_NEAR(sim.camera().newestExposure(), 0.2, 1e-9) << "no exposure after the dropout";
  CameraFrame frame;
  ASSERT_TRUE(sim.camera().tryGrab(frame));
  EXPECT_NEAR(frame.stamp, 0.2, 1e-9);
}

// A worker thread blocked in grab() wakes on the next exposure, and
// close() ends the stream.
TEST(SimCamera, GrabWaitsForTheNextExposureAndEndsOnClose) {
  Simulator sim(model(), defaultPlant(), testing::quietScenario());
  CameraFrame first;
  ASSERT_TRUE(sim.camera().grab(first));  // the exposure at t = 0 is pending
  std::atomic<double> stamp{-1.0};
  bool ended = false;
  std::thread worker([&] {
    CameraFrame frame;
    if (sim.camera().grab(frame)) {
      stamp = frame.stamp;
    }
    ended = !sim.camera().grab(frame);
  });
  sim.step(0.1);
  // close() must come after the worker has its frame, or it would end first.
  while (stamp.load() < 0.0) {
    std::this_thread::yield();
  }
  sim.camera().close();
  worker.join();
  EXPECT_NEAR(stamp, 0.1, 1e-9);
  EXPECT_TRUE(ended);
}

}  // namespace
}  // namespace uvms::drivers::sim
