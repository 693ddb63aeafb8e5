#include <gtest/gtest.h>

#include "tests/mission/nodes/fake_robot.hpp"

namespace uvms::mission {
namespace {

using bt::Status;
using testing::Harness;
using testing::singleNodeTree;

TEST(SetVehicleControlMode, OnlyTheListedDofsStayVelocityControlled) {
  Harness h(singleNodeTree("{type: SetVehicleControlMode, ports: {velocity_dofs: heave}}"));
  EXPECT_EQ(h.tick(), Status::Success);
  EXPECT_EQ(h.robot.velocity_dofs, (std::array<bool, 6>{false, false, true, false, false, false}));
}

TEST(SetVehicleControlMode, UnknownDofFailsAndChangesNothing) {
  Harness h(
      singleNodeTree("{type: SetVehicleControlMode, ports: {velocity_dofs: \"heave, yawn\"}}"));
  EXPECT_EQ(h.tick(), Status::Failure);
  EXPECT_EQ(h.robot.velocity_dofs, (std::array<bool, 6>{true, true, true, false, false, true}));
}

TEST(HoldTrim, HoldsByDefaultAndReleasesWhenAsked) {
  Harness hold(singleNodeTree("{type: HoldTrim}"));
  EXPECT_EQ(hold.tick(), Status::Success);
  EXPECT_TRUE(hold.robot.trim_held);

  Harness release(singleNodeTree("{type: HoldTrim, ports: {held: false}}"));
  release.robot.trim_held = true;
  EXPECT_EQ(release.tick(), Status::Success);
  EXPECT_FALSE(release.robot.trim_held);
}

TEST(IsAttached, ComparesTheVehicleWithTheDockedPose) {
  Harness h(
      "trees:\n  T:\n    root:\n      type: Sequence\n      children:\n"
      "        - {type: RecordVehiclePose, ports: {pose: \"{docked}\"}}\n"
      "        - {type: IsAttached, ports: {docked_pose: \"{docked}\", max_drift: 0.1}}\n");
  h.robot.vehicle.translation() << 5, 0, 10;
  EXPECT_EQ(h.tick(), Status::Success);
  const Eigen::Isometry3d* docked = h.tree->blackboard().get<Eigen::Isometry3d>("docked");
  ASSERT_NE(docked, nullptr);
  EXPECT_TRUE(docked->translation().isApprox(Eigen::Vector3d(5, 0, 10)));
}

TEST(IsAttached, DriftBeyondTheLimitIsDetachment) {
  Harness h(
      singleNodeTree("{type: IsAttached, ports: {docked_pose: {position: [0, 0, 10], "
                     "orientation: [1, 0, 0, 0]}, max_drift: 0.1}}"));
  h.robot.vehicle.translation() << 0.05, 0.05, 10;
  EXPECT_EQ(h.tick(), Status::Success);
  h.robot.vehicle.translation() << 0.1, 0.05, 10;
  EXPECT_EQ(h.tick(), Status::Failure);
}

// A navigation that dead-reckons (the DVL lost) wanders by its own
// uncertainty: a drift within three of its sigmas past the limit is not a
// detachment, one beyond them is.
TEST(IsAttached, TheNavigationsOwnDriftSinceAnchoringWidensTheLimit) {
  Harness h(
      singleNodeTree("{type: IsAttached, ports: {docked_pose: {position: [0, 0, 10], "
                     "orientation: [1, 0, 0, 0]}, max_drift: 0.1}}"));
  h.robot.vehicle.translation() << 0.3, 0.0, 10;
  EXPECT_EQ(h.tick(), Status::Failure);
  h.robot.drift_stddev = 0.08;  // limit 0.1 + 3 x 0.08 = 0.34 m
  EXPECT_EQ(h.tick(), Status::Success);
  h.robot.vehicle.translation() << 0.35, 0.0, 10;
  EXPECT_EQ(h.tick(), Status::Failure);
}

TEST(TestAttachment, AHeldVehicleSucceedsAndTheFeedForwardIsCleared) {
  Harness h(
      singleNodeTree("{type: TestAttachment, ports: {surge_velocity: -0.2, duration: 0.25}}"));
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_DOUBLE_EQ(h.robot.velocity_feed_forward.at("auv_velocity")[0], -0.2);
  EXPECT_TRUE(h.robot.enabled.at("auv_velocity"));
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_EQ(h.tick(), Status::Success);
  EXPECT_DOUBLE_EQ(h.robot.velocity_feed_forward.at("auv_velocity")[0], 0.0);
  EXPECT_FALSE(h.robot.enabled.at("auv_velocity"));
}

TEST(TestAttachment, AVehicleThatMovesFails) {
  Harness h(singleNodeTree("{type: TestAttachment, ports: {max_drift: 0.05, duration: 3}}"));
  EXPECT_EQ(h.tick(), Status::Running);
  h.robot.vehicle.translation() << -0.06, 0, 0;
  EXPECT_EQ(h.tick(), Status::Failure);
  EXPECT_FALSE(h.robot.enabled.at("auv_velocity"));
}

TEST(Surface, KeepsTheHorizontalPoseAndRisesToTheDepth) {
  Harness h(singleNodeTree("{type: Surface, ports: {depth: 0.5, tolerance: 0.3}}"));
  h.robot.vehicle =
      Eigen::Translation3d(3, 4, 12) * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(h.tick(), Status::Running);
  const Eigen::Isometry3d& target = h.robot.targets.at("auv_position");
  EXPECT_TRUE(target.translation().isApprox(Eigen::Vector3d(3, 4, 0.5)));
  EXPECT_TRUE(target.linear().isApprox(h.robot.vehicle.linear()));
  h.robot.vehicle.translation().z() = 0.7;
  EXPECT_EQ(h.tick(), Status::Success);
}

// Docked, the heading task was switched off; rising, the vehicle holds the
// heading it has (the node says so), so the node turns the task back on.
TEST(Surface, HoldsTheHeadingItSaysItHolds) {
  Harness h(singleNodeTree("{type: Surface, ports: {depth: 0.5}}"));
  h.robot.enabled["auv_heading"] = false;
  h.robot.vehicle =
      Eigen::Translation3d(3, 4, 12) * Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_TRUE(h.robot.enabled.at("auv_heading"));
  EXPECT_TRUE(h.robot.targets.at("auv_heading").linear().isApprox(h.robot.vehicle.linear()));
}

}  // namespace
}  // namespace uvms::mission
