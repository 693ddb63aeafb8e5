#include "libuvms/tp/task_hierarchy.hpp"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libuvms/tp/joint_limit_task.hpp"
#include "libuvms/tp/pose_task.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

using testing::girona1000;
using ::testing::HasSubstr;

TEST(TaskHierarchy, DefaultFileIsTable1) {
  const TaskHierarchy h = loadTaskHierarchy(girona1000(), testing::defaultHierarchyPath());
  ASSERT_EQ(h.size(), 7);
  const char* names[] = {"joint_limits",           "auv_position", "auv_heading",
                         "auv_velocity",           "eca_ee_pose",  "bravo_ee_pose",
                         "bravo_ee_compliant_pose"};
  const TaskType types[] = {
      TaskType::kJointLimits, TaskType::kPose, TaskType::kHeading, TaskType::kVehicleVelocity,
      TaskType::kPose,        TaskType::kPose, TaskType::kPose};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(h.task(i).name(), names[i]);
    EXPECT_EQ(h.task(i).type(), types[i]) << names[i];
    EXPECT_EQ(h.find(names[i]), TaskId(i));
  }
  EXPECT_FALSE(h.find("nope").valid());
  EXPECT_EQ(h.options().recursion, Recursion::kProjectedResidual);
  // Task 4 is feed-forward only.
  EXPECT_EQ(h.task(3).gain().norm(), 0.0);
  // Joint limits watch all ten arm joints.
  EXPECT_EQ(h.task(0).dimension(), 10);
  EXPECT_EQ(static_cast<const PoseTask&>(h.task(1)).components(), PoseComponents::kPosition);
  // controller_vectorial.yaml max_velocity_x/y/z/yaw; roll and pitch not controlled.
  const VelocityVector& limits = h.velocityLimits();
  EXPECT_EQ(limits[kSurge], 0.5);
  EXPECT_EQ(limits[kSway], 0.25);
  EXPECT_EQ(limits[kHeave], 0.4);
  EXPECT_EQ(limits[kYaw], 0.3);
  EXPECT_TRUE(std::isinf(limits[kRoll]));
  EXPECT_TRUE(std::isinf(limits[kPitch]));
  EXPECT_FALSE(h.controlledColumns()[kRoll]);
  EXPECT_FALSE(h.controlledColumns()[kPitch]);
  // Joint limits from the URDF: the Bravo's 0.5 rad/s, the ECA's 0.3 rad/s.
  const Model& model = girona1000();
  EXPECT_EQ(limits[model.joints[model.findJoint("bravo_joint1")].zeta_index], 0.5);
  EXPECT_EQ(limits[model.joints[model.findJoint("eca_joint1")].zeta_index], 0.3);
}

std::string kSolver =
    "solver: {recursion: post_projection, singular_value_threshold: 0.05, max_damping: 0.05,\n"
    "         ramp_time: 1.0, max_running_transitions: 2}\n"
    "vehicle_velocity_limits: {surge: 0.5, sway: 0.25, heave: 0.4, roll: 0, pitch: 0.1, yaw: "
    "0.3}\n";

std::string loadError(const std::string& text) {
  try {
    parseTaskHierarchy(girona1000(), ConfigNode::parse(text, "tp.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TaskHierarchy, ParsesTheRecursionAndPerTaskRampTime) {
  const TaskHierarchy h = parseTaskHierarchy(
      girona1000(),
      ConfigNode::parse(kSolver +
                            "tasks:\n"
                            "  - {name: h, type: heading, frame: base_link, enabled: true,\n"
                            "     gain: 1, tolerance: 0.1, max_angular_velocity: 0.3, ramp_time: "
                            "0.2}\n"
                            "  - {name: g, type: heading, frame: base_link, enabled: false,\n"
                            "     gain: 1, tolerance: 0.1, max_angular_velocity: 0.3}\n",
                        "tp.yaml"));
  EXPECT_EQ(h.options().recursion, Recursion::kPostProjection);
  EXPECT_EQ(h.task(0).rampTime(), 0.2);
  EXPECT_EQ(h.task(1).rampTime(), 1.0);  // the solver's default
  EXPECT_FALSE(h.task(1).enabledAtStart());
}

struct BadFile {
  const char* what;
  std::string text;
  const char* expected;  // file:line plus the message
};

class TaskHierarchyErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(TaskHierarchyErrors, NameFileLineAndKey) {
  const std::string message = loadError(GetParam().text);
  EXPECT_THAT(message, HasSubstr(GetParam().expected)) << GetParam().what;
}

const char* kHeadingTask =
    "type: heading, frame: base_link, enabled: true, gain: 1, tolerance: 0.1, "
    "max_angular_velocity: 0.3}\n";

INSTANTIATE_TEST_SUITE_P(
    Files, TaskHierarchyErrors,
    ::testing::Values(
        BadFile{"unknown recursion",
                "solver: {recursion: pseudo, singular_value_threshold: 0.05, max_damping: 0.05,\n"
                "  ramp_time: 1}\n",
                "tp.yaml:1:21: solver.recursion: unknown recursion 'pseudo'"},
        BadFile{"unknown top-level key", kSolver + "task: []\n", "tp.yaml:4:1: unknown key 'task'"},
        BadFile{"unknown task type",
                kSolver + "tasks:\n  - {name: a, type: hover, enabled: true, gain: 1}\n",
                "tp.yaml:5:21: tasks[0].type: unknown task type 'hover'"},
        BadFile{"unknown frame",
                kSolver + "tasks:\n"
                          "  - {name: a, type: heading, frame: bravo_tip, enabled: true, gain: 1,\n"
                          "     tolerance: 0.1, max_angular_velocity: 0.3}\n",
                "tp.yaml:5:37: tasks[0].frame: unknown frame 'bravo_tip'"},
        BadFile{"duplicate name",
                kSolver + "tasks:\n  - {name: a, " + kHeadingTask + "  - {name: a, " + kHeadingTask,
                "tp.yaml:6:12: tasks[1].name: duplicate task name 'a'"},
        BadFile{"misspelled task key",
                kSolver + "tasks:\n"
                          "  - {name: a, type: heading, frame: base_link, enabled: true, gain: 1,\n"
                          "     tolerence: 0.1, max_angular_velocity: 0.3}\n",
                "tp.yaml:6:6: tasks[0]: unknown key 'tolerence'"},
        BadFile{"missing key",
                kSolver + "tasks:\n"
                          "  - {name: a, type: heading, frame: base_link, enabled: true, gain: 1,\n"
                          "     max_angular_velocity: 0.3}\n",
                "tasks[0]: missing required key 'tolerance'"},
        BadFile{"gain list of the wrong size",
                kSolver + "tasks:\n"
                          "  - {name: a, type: pose, frame: base_link, components: position,\n"
                          "     enabled: true, gain: [1, 1], position_tolerance: 0.1,\n"
                          "     max_linear_velocity: 0.5}\n",
                "tp.yaml:6:27: tasks[0].gain: expected 3 numbers, got 2"},
        BadFile{"negative gain",
                kSolver +
                    "tasks:\n"
                    "  - {name: a, type: heading, frame: base_link, enabled: true, gain: -1,\n"
                    "     tolerance: 0.1, max_angular_velocity: 0.3}\n",
                "tp.yaml:5:69: tasks[0].gain: value -1 out of range"},
        BadFile{"orientation key on a position-only task",
                kSolver + "tasks:\n"
                          "  - {name: a, type: pose, frame: base_link, components: position,\n"
                          "     enabled: true, gain: 1, position_tolerance: 0.1,\n"
                          "     max_linear_velocity: 0.5, orientation_tolerance: 0.1}\n",
                "tp.yaml:7:32: tasks[0]: unknown key 'orientation_tolerance'"},
        BadFile{"velocity task on an uncontrolled DOF",
                kSolver +
                    "tasks:\n"
                    "  - {name: v, type: vehicle_velocity, dofs: [surge, roll], enabled: true,\n"
                    "     gain: 0, tolerance: 0.1}\n",
                "tp.yaml:5:53: tasks[0].dofs[1]: DOF 'roll' is not controlled"},
        BadFile{"unknown joint",
                kSolver +
                    "tasks:\n"
                    "  - {name: l, type: joint_limits, joints: [bravo_joint7], enabled: true,\n"
                    "     gain: 1, activation_margin: 0.1, hysteresis: 0.05, release_velocity: "
                    "0}\n",
                "tp.yaml:5:44: tasks[0].joints[0]: unknown joint 'bravo_joint7'"},
        // eca_joint1 spans 3.14 rad, eca_joint2 only 2.4 (< 2 (1.0 + 0.3)): the first too narrow.
        BadFile{"band wider than the joint range",
                kSolver + "tasks:\n"
                          "  - {name: l, type: joint_limits, enabled: true, gain: 1,\n"
                          "     activation_margin: 1.0, hysteresis: 0.3, release_velocity: 0}\n",
                "tp.yaml:6:25: tasks[0].activation_margin: joint 'eca_joint2' range 2.4"},
        BadFile{"controlled DOF without a velocity limit",
                "solver: {recursion: post_projection, singular_value_threshold: 0.05,\n"
                "  max_damping: 0.05, ramp_time: 1.0,\n"
                "  max_running_transitions: 2}\n"
                "vehicle_velocity_limits: {surge: 0, sway: 0.25, heave: 0.4, roll: 0, pitch: "
                "0.1, yaw: 0.3}\n",
                "tp.yaml:4:34: vehicle_velocity_limits.surge: a controlled DOF needs a positive"},
        BadFile{"too many blended transitions",
                "solver: {recursion: post_projection, singular_value_threshold: 0.05,\n"
                "  max_damping: 0.05, ramp_time: 1.0,\n"
                "  max_running_transitions: 5}\n",
                "tp.yaml:3:28: solver.max_running_transitions: expected an integer in [1, 4]"}));

// Names a program needs are resolved when it is built: a task renamed in the
// YAML is refused there, naming who needed it, the file and what it has.
TEST(TaskHierarchy, RequireRefusesAMissingTaskNamingFileAndKey) {
  const std::string path = testing::defaultHierarchyPath();
  const TaskHierarchy h = loadTaskHierarchy(girona1000(), path);
  EXPECT_EQ(h.require("auv_velocity", "runtime"), TaskId(3));
  EXPECT_EQ(h.source(), path);
  try {
    h.require("auv_speed", "vehicle runtime");
    ADD_FAILURE() << "no error for a missing task";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("vehicle runtime: no task 'auv_speed' in " + path +
                                    " (tasks: joint_limits auv_position"));
  }
  const ConfigNode node = ConfigNode::parse("ports: {task: auv_speed}\n", "tree.yaml");
  EXPECT_EQ(h.require(ConfigNode::parse("task: auv_heading\n", "tree.yaml")["task"]), TaskId(2));
  try {
    h.require(node["ports"]["task"]);
    ADD_FAILURE() << "no error for a missing task";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tree.yaml:1:15: ports.task: no task 'auv_speed'"));
  }
}

TEST(TaskHierarchy, MissingFileIsAnError) {
  EXPECT_THROW(loadTaskHierarchy(girona1000(), "/nonexistent/tp.yaml"), ConfigError);
}

}  // namespace
}  // namespace uvms
