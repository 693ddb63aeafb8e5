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

/// The whole survey tree against a fake robot whose trajectories finish at
/// once, near the surface; the tree ticks at 10 Hz.
struct Survey : ::testing::Test {
  testing::FakeRobot robot;
  ManualClock clock;
  bt::NodeFactory factory;
  std::unique_ptr<bt::Tree> tree;

  void SetUp() override {
    registerMissionNodes(factory);
    tree = bt::loadTree(kTree, factory, clock, robot.bindings());
    robot.trajectory_on_start = Progress::kSucceeded;
    robot.vehicle.translation() << 0, 0, 0.2;  // already near the surface
  }
  /// Ticks until the tree ends or `max_ticks`; `before(tick)` runs before
  /// each tick. Returns the status and the number of ticks.
  template <class Before>
  std::pair<Status, int> run(int max_ticks, Before before) {
    Status status = Status::Running;
    int ticks = 0;
    for (; ticks < max_ticks && status == Status::Running; ++ticks) {
      clock.advance(0.1);
      before(ticks);
      status = tree->tick();
    }
    return {status, ticks};
  }
  std::pair<Status, int> run(int max_ticks) {
    return run(max_ticks, [](int) {});
  }
};

TEST_F(Survey, ALocalizationFailureRunsTheAbortAndFails) {
  robot.localization_on_start = Progress::kFailed;
  robot.fix.failure = "no markers";
  const auto [status, ticks] = run(200);
  EXPECT_EQ(status, Status::Failure);
  EXPECT_EQ(robot.localizations, 3);  // RetryUntilSuccessful(3)
  ASSERT_GE(robot.phases.size(), 2U);
  EXPECT_EQ(robot.phases.front(), "localize");
  EXPECT_EQ(robot.phases.back(), "abort");
  EXPECT_DOUBLE_EQ(robot.piston_command, 0.0);  // nothing attached: the piston stowed
  EXPECT_EQ(robot.following["eca"], "eca_fold");
}

// Free-swimming (not attached) with the piston's device lost: the abort's
// release has nothing to undo and goes on at once, so the arms fold and the
// vehicle surfaces without waiting for the piston.
TEST_F(Survey, APistonLostWhileFreeSwimmingDoesNotHoldUpTheFoldAndTheAscent) {
  robot.latched["eca_piston"] = "heartbeat lost";
  robot.piston = 0.08;
  const auto [status, ticks] = run(1000);
  EXPECT_EQ(status, Status::Failure);
  EXPECT_DOUBLE_EQ(robot.piston_command, -1.0);
  EXPECT_THAT(robot.cleared, ::testing::IsEmpty());
  EXPECT_EQ(robot.following["eca"], "eca_fold");
  EXPECT_TRUE(robot.enabled["auv_position"]);  // Surface ran
  EXPECT_LT(ticks, 50);                        // no 10 s wait for the piston
}

// A device fault latched from the start: the reactive health check fails the
// first phase at its first tick (nothing is localized) and the abort runs.
// The vehicle is on the structure and the piston's device never reports ok: the probe is withdrawn
// (the Bravo folds) and each of the three release attempts waits for the piston in vain
// (ClearFault's 10 s), so the magnet is never commanded, the recovery fails
// there and the ECA is not folded with the vehicle still on the structure.
TEST_F(Survey, ALatchedFaultAbortsAtOnceAndAReleaseThatCannotActIsRetriedThenFails) {
  robot.latched["eca_piston"] = "heartbeat lost";
  robot.piston = 0.08;
  robot.attached = true;
  const auto [status, ticks] = run(1000);
  EXPECT_EQ(status, Status::Failure);
  EXPECT_EQ(robot.localizations, 0);
  EXPECT_THAT(robot.phases, ::testing::ElementsAre("abort"));
  EXPECT_EQ(robot.following["bravo"], "bravo_fold");
  EXPECT_EQ(robot.following.count("eca"), 0U);
  EXPECT_DOUBLE_EQ(robot.piston_command, -1.0);
  // Three attempts of 10 s each (the tree ticks at 10 Hz here).
  EXPECT_GE(ticks, 300);
  EXPECT_LT(ticks, 320);
}

// The same, with the piston's device reporting ok again during the second
// attempt: its latch is cleared, the magnet retracts, the arms fold and the
// vehicle surfaces; the mission still fails (a phase failed).
TEST_F(Survey, AReleaseRetriedAfterThePistonRecoversFoldsAndSurfaces) {
  robot.latched["eca_piston"] = "heartbeat lost";
  robot.piston = 0.08;
  robot.attached = true;
  const auto [status, ticks] = run(1000, [&](int tick) {
    if (tick == 150) {
      robot.reports_ok["eca_piston"] = true;
    }
    if (robot.piston_command == 0.0) {
      robot.piston = 0.0;
    }
  });
  EXPECT_EQ(status, Status::Failure);
  EXPECT_THAT(robot.cleared, ::testing::ElementsAre("eca_piston"));
  EXPECT_DOUBLE_EQ(robot.piston_command, 0.0);
  EXPECT_EQ(robot.following["eca"], "eca_fold");
  EXPECT_TRUE(robot.enabled["auv_position"]);  // Surface ran
}

// The probing phase alone on three points whose touches settle, except at
// the point `failing` (1-based; 0: none), which never settles. Returns the
// phase's status, the points it reached and those with a CP reading.
struct ProbeRun {
  Status status;
  std::vector<int> points;
  std::vector<int> read;
};
ProbeRun probe(int failing) {
  const std::string yaml =
      "include: [" UVMS_SOURCE_DIR
      "/mission/trees/probing.yaml]\n"
      "main_tree: T\n"
      "trees:\n"
      "  T:\n"
      "    ports: {probes: {type: pose_stack, direction: inout}, docked: {type: pose, "
      "direction: input}}\n"
      "    root: {type: SubTree, tree: Probing, ports: {probes: \"{probes}\", "
      "docked: \"{docked}\"}}\n";
  testing::FakeRobot robot;
  ManualClock clock;
  bt::NodeFactory factory;
  registerMissionNodes(factory);
  const auto tree =
      bt::buildTree(bt::parseDocument(yaml, "probe_test.yaml"), factory, clock, robot.bindings());
  tree->blackboard().set("probes", bt::PoseStack(3, Eigen::Isometry3d::Identity()));
  tree->blackboard().set("docked", Eigen::Isometry3d::Identity());
  robot.contact.force = 20.0;
  Status status = Status::Running;
  for (int tick = 0; tick < 5000 && status == Status::Running; ++tick) {
    const bool fails = static_cast<int>(robot.probe_points.size()) == failing;
    robot.contact.settled_time = fails ? 0.0 : 10.0;
    robot.meterReads(clock.now(), -0.95);
    clock.advance(0.1);
    status = tree->tick();
  }
  EXPECT_EQ(robot.contacts_begun, robot.contacts_ended);  // every touch ended, kept or not
  std::vector<int> read;
  for (const CpPointReading& reading : robot.cp_readings) {
    read.push_back(reading.point);
  }
  return {status, robot.probe_points, read};
}

TEST(MissionTrees, ProbingSucceedsWhenEveryPointIsTouched) {
  const auto [status, points, read] = probe(0);
  EXPECT_EQ(status, Status::Success);
  EXPECT_EQ(points, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(read, (std::vector<int>{1, 2, 3}));  // one settled CP reading per point
}

// A failed touch fails the probing wherever it happens: in the middle, and
// at the last point, where the stack is already empty (a loop that ended on
// the first failure used to pass then).
TEST(MissionTrees, AFailedTouchFailsTheProbingTheLastPointIncluded) {
  for (int failing : {2, 3}) {
    const auto [status, points, read] = probe(failing);
    EXPECT_EQ(status, Status::Failure) << "failing point " << failing;
    EXPECT_EQ(static_cast<int>(points.size()), failing);
    EXPECT_EQ(static_cast<int>(read.size()), failing - 1);  // none at the failing point
  }
}

}  // namespace
}  // namespace uvms::mission
