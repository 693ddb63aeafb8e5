// The mission trees of mission/trees load, pass every static check, and
// drive the mission's phases in order against a fake robot.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mission/bt/check.hpp"
#include "mission/bt/document.hpp"
#include "tests/mission/nodes/fake_robot.hpp"

namespace uvms::mission {
namespace {

using bt::Status;

const std::string kTree = UVMS_SOURCE_DIR "/mission/trees/cp_survey.yaml";

TEST(MissionTrees, EveryFileLoadsWithoutDiagnostics) {
  const bt::TreeDocument document = bt::loadDocument(kTree);
  EXPECT_THAT(document.diagnostics, ::testing::IsEmpty());
  for (const char* id :
       {"CpSurvey", "Abort", "Docking", "Probing", "Undocking", "UnfoldArms", "FoldArms"}) {
    EXPECT_NE(document.find(id), nullptr) << id;
  }
}

TEST(MissionTrees, TheSurveyBuildsWithTheMissionNodes) {
  testing::FakeRobot robot;
  ManualClock clock;
  bt::NodeFactory factory;
  registerMissionNodes(factory);
  const auto tree = bt::loadTree(kTree, factory, clock, robot.bindings());
  EXPECT_EQ(tree->id(), "CpSurvey");
  EXPECT_GT(tree->nodes().size(), 60U);
}

TEST(MissionTrees, ALocalizationFailureRunsTheAbortAndFails) {
  testing::FakeRobot robot;
  ManualClock clock;
  bt::NodeFactory factory;
  registerMissionNodes(factory);
  const auto tree = bt::loadTree(kTree, factory, clock, robot.bindings());
  robot.localization_on_start = Progress::kFailed;
  robot.fix.failure = "no markers";
  robot.trajectory_on_start = Progress::kSucceeded;
  robot.vehicle.translation() << 0, 0, 0.2;  // already near the surface
  Status status = Status::Running;
  for (int tick = 0; tick < 200 && status == Status::Running; ++tick) {
    clock.advance(0.1);
    status = tree->tick();
  }
  EXPECT_EQ(status, Status::Failure);
  EXPECT_EQ(robot.localizations, 3);  // RetryUntilSuccessful(3)
  ASSERT_GE(robot.phases.size(), 2U);
  EXPECT_EQ(robot.phases.front(), "localize");
  EXPECT_EQ(robot.phases.back(), "abort");
  EXPECT_DOUBLE_EQ(robot.piston_command, 0.0);  // magnet retracted in the abort
}

}  // namespace
}  // namespace uvms::mission
