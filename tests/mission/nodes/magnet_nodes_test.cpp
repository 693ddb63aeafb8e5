#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/mission/nodes/fake_robot.hpp"

namespace uvms::mission {
namespace {

using bt::Status;
using testing::Harness;
using testing::singleNodeTree;

TEST(ExtendMagnet, CommandsTheUpperLimitAndWaitsForIt) {
  Harness h(singleNodeTree("{type: ExtendMagnet, ports: {tolerance: 0.002}}"));
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_DOUBLE_EQ(h.robot.piston_command, 0.08);
  h.robot.piston = 0.07;
  EXPECT_EQ(h.tick(), Status::Running);
  h.robot.piston = 0.0795;
  EXPECT_EQ(h.tick(), Status::Success);
}

TEST(RetractMagnet, CommandsTheLowerLimitAndTimesOut) {
  Harness h(singleNodeTree("{type: RetractMagnet, ports: {timeout: 0.15}}"));
  h.robot.piston = 0.08;
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_DOUBLE_EQ(h.robot.piston_command, 0.0);
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_EQ(h.tick(), Status::Failure);
}

TEST(MagnetContactDetected, ADecelerationBelowTheThresholdIsContact) {
  Harness h(singleNodeTree("{type: MagnetContactDetected, ports: {threshold: -0.05}}"));
  h.robot.surge_acceleration = -0.01;
  EXPECT_EQ(h.tick(), Status::Failure);
  h.robot.surge_acceleration = -0.2;
  EXPECT_EQ(h.tick(), Status::Success);
}

TEST(MagnetContactDetected, APositiveThresholdIsRejectedAtLoad) {
  try {
    Harness h(singleNodeTree("{type: MagnetContactDetected, ports: {threshold: 0.05}}"));
    FAIL() << "expected a TreeError";
  } catch (const bt::TreeError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("must be negative"));
  }
}

TEST(MagnetAttached, FollowsTheVehiclesOwnRecordOfBeingOnTheStructure) {
  Harness h(singleNodeTree("{type: MagnetAttached}"));
  EXPECT_EQ(h.tick(), Status::Failure);
  h.robot.attached = true;
  EXPECT_EQ(h.tick(), Status::Success);
  h.robot.attached = false;
  EXPECT_EQ(h.tick(), Status::Failure);
}

}  // namespace
}  // namespace uvms::mission
