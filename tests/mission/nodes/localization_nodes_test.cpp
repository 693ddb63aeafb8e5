#include <gtest/gtest.h>

#include "tests/mission/nodes/fake_robot.hpp"

namespace uvms::mission {
namespace {

using bt::PoseStack;
using bt::Status;
using testing::Harness;
using testing::singleNodeTree;

Eigen::Isometry3d at(double x) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, 0, 0));
}

TEST(LocalizeStructure, WritesTheAttachPoseAndTheProbeStack) {
  Harness h(
      "trees:\n  T:\n    root:\n      type: Sequence\n      children:\n"
      "        - {type: LocalizeStructure, ports: {attach: \"{attach}\", probes: \"{probes}\"}}\n"
      "        - {type: IsSetpointsStackEmpty, ports: {stack: \"{probes}\"}}\n");
  EXPECT_EQ(h.tick(), Status::Running);
  EXPECT_EQ(h.robot.localizations, 1);
  h.robot.fix.attach = at(7);
  h.robot.fix.probes = {at(1), at(2)};
  h.robot.localization = Progress::kSucceeded;
  EXPECT_EQ(h.tick(), Status::Failure);  // the stack is not empty
  const auto* probes = h.tree->blackboard().get<PoseStack>("probes");
  ASSERT_NE(probes, nullptr);
  ASSERT_EQ(probes->size(), 2U);
  EXPECT_DOUBLE_EQ(probes->back().translation().x(), 2.0);
  EXPECT_DOUBLE_EQ(h.tree->blackboard().get<Eigen::Isometry3d>("attach")->translation().x(), 7.0);
}

TEST(LocalizeStructure, FailureIsReportedWithTheReason) {
  Harness h(singleNodeTree("{type: LocalizeStructure, ports: {attach: \"{a}\", probes: \"{p}\"}}"));
  h.tick();
  h.robot.fix.failure = "only 2 trusted markers";
  h.robot.localization = Progress::kFailed;
  EXPECT_EQ(h.tick(), Status::Failure);
  EXPECT_EQ(h.tree->runtimeErrors(), 1U);
}

TEST(PopSetpoint, PopsTheTopUntilEmpty) {
  Harness h(singleNodeTree("{type: PopSetpoint, ports: {stack: \"{s}\", setpoint: \"{p}\"}}",
                           "{s: {type: pose_stack}}"));
  h.tree->blackboard().set("s", PoseStack{at(1), at(2)});
  EXPECT_EQ(h.tick(), Status::Success);
  EXPECT_DOUBLE_EQ(h.tree->blackboard().get<Eigen::Isometry3d>("p")->translation().x(), 2.0);
  EXPECT_EQ(h.tick(), Status::Success);
  EXPECT_DOUBLE_EQ(h.tree->blackboard().get<Eigen::Isometry3d>("p")->translation().x(), 1.0);
  EXPECT_EQ(h.tick(), Status::Failure);
  EXPECT_EQ(h.robot.probe_points, (std::vector<int>{1, 2}));
}

TEST(SetPhase, ReportsThePhase) {
  Harness h(singleNodeTree("{type: SetPhase, ports: {phase: dock}}"));
  EXPECT_EQ(h.tick(), Status::Success);
  EXPECT_EQ(h.robot.phases, (std::vector<std::string>{"dock"}));
}

// A point put back goes on top, where the next PopSetpoint takes it.
TEST(PushSetpoint, PutsThePointBackOnTop) {
  Harness h(
      "trees:\n  T:\n    ports: {probes: {type: pose_stack}}\n    root:\n      type: Sequence\n"
      "      children:\n"
      "        - {type: PopSetpoint, ports: {stack: \"{probes}\", setpoint: \"{point}\"}}\n"
      "        - {type: PushSetpoint, ports: {stack: \"{probes}\", setpoint: \"{point}\"}}\n");
  h.tree->blackboard().set("probes", PoseStack{at(1), at(2)});
  EXPECT_EQ(h.tick(), Status::Success);
  const auto* probes = h.tree->blackboard().get<PoseStack>("probes");
  ASSERT_EQ(probes->size(), 2U);
  EXPECT_DOUBLE_EQ(probes->back().translation().x(), 2.0);
}

}  // namespace
}  // namespace uvms::mission
