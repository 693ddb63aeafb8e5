#include "libuvms/localization/marker_map.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace uvms {
namespace {

// The forward camera's extrinsic (apps/config/camera.yaml).
Eigen::Isometry3d bodyTCamera() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  pose.translation() << 0.5, 0.0, 0.136;
  return pose;
}

Eigen::Isometry3d vehicle(double x, double y, double z, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  pose.translation() << x, y, z;
  return pose;
}

// A tag at `position` facing west (towards a vehicle looking east).
Eigen::Isometry3d tagAt(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(2) = -Eigen::Vector3d::UnitX();
  pose.linear().col(1) = -Eigen::Vector3d::UnitZ();
  pose.linear().col(0) = pose.linear().col(1).cross(pose.linear().col(2));
  pose.translation() = position;
  return pose;
}

MarkerObservation observe(int id, const Eigen::Isometry3d& world_T_body,
                          const Eigen::Isometry3d& world_T_marker) {
  MarkerObservation observation;
  observation.id = id;
  observation.camera_T_marker = (world_T_body * bodyTCamera()).inverse() * world_T_marker;
  observation.decision_margin = 120.0;
  observation.reprojection_error = 0.2;
  return observation;
}

TEST(MarkerMap, PutsDetectionsInNedThroughBodyAndCamera) {
  MarkerMap map(MarkerMapConfig{}, bodyTCamera());
  const Eigen::Isometry3d tag = tagAt({4.0, 1.0, 2.5});
  for (int i = 0; i < 5; ++i) {
    const Eigen::Isometry3d body = vehicle(0.2 * i, 0.5 - 0.1 * i, 2.2, 0.1 * i - 0.2);
    const MarkerMapUpdate update = map.add(body, {observe(3, body, tag)});
    EXPECT_TRUE(update.pose_valid);
    EXPECT_EQ(update.accepted, 1);
  }
  const auto estimates = map.estimates();
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_EQ(estimates[0].id, 3);
  EXPECT_TRUE(estimates[0].position.isApprox(Eigen::Vector3d(4.0, 1.0, 2.5), 1e-9));
  EXPECT_TRUE(estimates[0].normal.isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_EQ(estimates[0].observations, 5);
  EXPECT_TRUE(estimates[0].trusted);
  EXPECT_EQ(map.trustedCount(), 1);
}

TEST(MarkerMap, RejectsOutlyingObservations) {
  MarkerMap map(MarkerMapConfig{}, bodyTCamera());
  const Eigen::Vector3d truth(5.0, -1.0, 3.0);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int i = 0; i < 23; ++i) {
    const Eigen::Isometry3d body = vehicle(1.0, -1.0 + 0.02 * i, 3.0, 0.0);
    Eigen::Vector3d seen = truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (i % 7 == 3) {
      seen += Eigen::Vector3d(0.0, 0.5, -0.3);  // three bad poses
    }
    EXPECT_TRUE(map.add(body, {observe(8, body, tagAt(seen))}).pose_valid);
  }
  const MarkerEstimate estimate = map.estimates().at(0);
  EXPECT_EQ(estimate.outliers, 3);
  EXPECT_EQ(estimate.observations, 20);
  EXPECT_LT((estimate.position - truth).norm(), 0.01);
  EXPECT_NEAR(estimate.spread, 0.01 * std::sqrt(3.0), 0.006);
  EXPECT_TRUE(estimate.trusted);
}

TEST(MarkerMap, WeightsObservationsByInverseSquaredRange) {
  MarkerMap map(MarkerMapConfig{}, bodyTCamera());
  const Eigen::Vector3d near_seen(5.0, 0.0, 2.0);
  const Eigen::Vector3d far_seen(5.0, 0.03, 2.0);
  // Camera 1 m from the first sighting, 2 m from the second (camera x offset 0.5 m).
  const Eigen::Isometry3d near_body = vehicle(3.5, 0.0, 1.864, 0.0);
  const Eigen::Isometry3d far_body = vehicle(2.5, 0.03, 1.864, 0.0);
  const double near_range =
      observe(1, near_body, tagAt(near_seen)).camera_T_marker.translation().norm();
  const double far_range =
      observe(1, far_body, tagAt(far_seen)).camera_T_marker.translation().norm();
  EXPECT_TRUE(map.add(near_body, {observe(1, near_body, tagAt(near_seen))}).pose_valid);
  EXPECT_TRUE(map.add(far_body, {observe(1, far_body, tagAt(far_seen))}).pose_valid);
  const double wn = 1.0 / (near_range * near_range);
  const double wf = 1.0 / (far_range * far_range);
  const Eigen::Vector3d expected = (wn * near_seen + wf * far_seen) / (wn + wf);
  EXPECT_TRUE(map.estimates().at(0).position.isApprox(expected, 1e-9));
}

TEST(MarkerMap, GatesSingleDetections) {
  MarkerMapConfig config;
  config.known_ids = {1, 2};
  config.max_range = 5.0;
  MarkerMap map(config, bodyTCamera());
  const Eigen::Isometry3d body = vehicle(0.0, 0.0, 2.0, 0.0);
  MarkerObservation good = observe(1, body, tagAt({3.0, 0.0, 2.0}));
  MarkerObservation weak = good;
  weak.decision_margin = 10.0;
  MarkerObservation smeared = good;
  smeared.reprojection_error = 4.0;
  MarkerObservation far = observe(2, body, tagAt({9.0, 0.0, 2.0}));
  MarkerObservation stranger = good;
  stranger.id = 77;
  MarkerObservation broken = good;
  broken.camera_T_marker.translation().x() = NAN;
  const MarkerMapUpdate update = map.add(body, {good, weak, smeared, far, stranger, broken});
  EXPECT_TRUE(update.pose_valid);
  EXPECT_EQ(update.accepted, 1);
  EXPECT_EQ(update.rejected_quality, 3);
  EXPECT_EQ(update.rejected_range, 1);
  EXPECT_EQ(update.rejected_id, 1);
}

TEST(MarkerMap, RejectsFramesWithoutValidNavigation) {
  MarkerMap map(MarkerMapConfig{}, bodyTCamera());
  const Eigen::Isometry3d body = vehicle(0.0, 0.0, 2.0, 0.0);
  const MarkerObservation good = observe(1, body, tagAt({3.0, 0.0, 2.0}));
  Eigen::Isometry3d nan_body = body;
  nan_body.translation().z() = NAN;
  const MarkerMapUpdate update = map.add(nan_body, {good});
  EXPECT_FALSE(update.pose_valid);
  EXPECT_EQ(update.accepted, 0);
  EXPECT_TRUE(map.estimates().empty());
}

TEST(MarkerMap, LooksUpTheNavigationAtTheImageStamp) {
  MarkerMap map(MarkerMapConfig{}, bodyTCamera());
  PoseHistory history(16, 0.5);
  EXPECT_TRUE(history.push(10.0, vehicle(0.0, 0.0, 2.0, 0.0)));
  EXPECT_TRUE(history.push(10.1, vehicle(0.1, 0.0, 2.0, 0.0)));
  // The image was taken at 10.04 s, when the vehicle was at x = 0.04.
  const Eigen::Isometry3d at_exposure = vehicle(0.04, 0.0, 2.0, 0.0);
  const Eigen::Vector3d tag(3.0, 0.2, 2.1);
  EXPECT_TRUE(map.add(10.04, history, {observe(4, at_exposure, tagAt(tag))}).pose_valid);
  EXPECT_TRUE(map.estimates().at(0).position.isApprox(tag, 1e-9));
  EXPECT_FALSE(map.add(10.2, history, {observe(4, at_exposure, tagAt(tag))}).pose_valid);
}

TEST(MarkerMap, TrustNeedsEnoughCloseObservations) {
  MarkerMapConfig config;
  config.min_observations = 4;
  config.max_spread = 0.02;
  MarkerMap map(config, bodyTCamera());
  const Eigen::Isometry3d body = vehicle(0.0, 0.0, 2.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(map.add(body, {observe(1, body, tagAt({3.0, 0.0, 2.0})),
                               observe(2, body, tagAt({3.0, 1.0 + 0.06 * (i % 2), 2.0}))})
                    .pose_valid);
  }
  EXPECT_EQ(map.trustedCount(), 0);  // 3 < 4 observations
  EXPECT_TRUE(map.add(body, {observe(1, body, tagAt({3.0, 0.0, 2.0})),
                             observe(2, body, tagAt({3.0, 1.06, 2.0}))})
                  .pose_valid);
  const auto estimates = map.estimates();
  EXPECT_TRUE(estimates.at(0).trusted);
  EXPECT_FALSE(estimates.at(1).trusted);  // 3 cm RMS spread > 2 cm
  // (not exactly 3 cm: the two positions are at slightly different ranges,
  // so their weights differ by about 1e-4)
  EXPECT_NEAR(estimates.at(1).spread, 0.03, 1e-5);
  ASSERT_EQ(map.trusted().size(), 1u);
  EXPECT_EQ(map.trusted()[0].id, 1);
}

TEST(MarkerMap, DropsTheOldestObservationsBeyondTheLimit) {
  MarkerMapConfig config;
  config.min_observations = 2;
  config.max_observations = 3;
  MarkerMap map(config, bodyTCamera());
  const Eigen::Isometry3d body = vehicle(0.0, 0.0, 2.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(map.add(body, {observe(1, body, tagAt({3.0, 0.0, 2.0}))}).pose_valid);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(map.add(body, {observe(1, body, tagAt({3.0, 0.5, 2.0}))}).pose_valid);
  }
  EXPECT_TRUE(map.estimates().at(0).position.isApprox(Eigen::Vector3d(3.0, 0.5, 2.0), 1e-9));
}

TEST(MarkerMapConfig, LoadsAndRejects) {
  const MarkerMapConfig config = loadMarkerMapConfig(
      ConfigNode::parse("known_ids: [1, 2, 3]\nmin_observations: 8\n", "map.yaml"));
  EXPECT_EQ(config.known_ids, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(config.min_observations, 8);
  EXPECT_DOUBLE_EQ(config.max_range, 8.0);
  try {
    loadMarkerMapConfig(ConfigNode::parse("max_range: 5\nmin_observation: 3\n", "map.yaml"));
    FAIL() << "accepted a misspelled key";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("map.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("min_observation"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadMarkerMapConfig(ConfigNode::parse("min_observations: 2.5\n", "map.yaml")),
               ConfigError);
  EXPECT_THROW(loadMarkerMapConfig(ConfigNode::parse("max_spread: -1\n", "map.yaml")), ConfigError);
}

}  // namespace
}  // namespace uvms
