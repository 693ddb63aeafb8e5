#include "libuvms/control/controller_manager.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "libuvms/control/joint_group_velocity_controller.hpp"
#include "libuvms/control/joint_position_controller.hpp"
#include "libuvms/control/joint_trajectory_controller.hpp"
#include "tests/libuvms/control/fake_joints.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

using ::testing::HasSubstr;

const std::string kControllers = UVMS_SOURCE_DIR "/apps/config/girona1000_controllers.yaml";

struct Fixture : ::testing::Test {
  Fixture() { manager.loadControllers(kControllers); }
  const Model& model = testing::girona1000();
  testing::FakeJoints joints{model};
  ControllerManager manager{model, joints.hardware};
};

using ControllerManagerTest = Fixture;

TEST_F(ControllerManagerTest, LoadsTheGirona1000ControllersStopped) {
  const std::vector<std::string> expected = {"bravo_velocity", "eca_velocity", "bravo_trajectory",
                                             "eca_trajectory", "eca_piston_position"};
  EXPECT_EQ(manager.controllerNames(), expected);
  EXPECT_TRUE(manager.runningControllers().empty());
  EXPECT_EQ(manager.get<JointTrajectoryController>("bravo_trajectory").joints().size(), 6U);
  EXPECT_EQ(manager.get<JointPositionController>("eca_piston_position").interface(),
            CommandInterface::kPosition);
  EXPECT_THROW(manager.get<JointTrajectoryController>("bravo_velocity"), std::invalid_argument);
  EXPECT_THROW(manager.get<JointTrajectoryController>("nope"), std::out_of_range);
}

TEST_F(ControllerManagerTest, RefusesAConflictingSwitchAndChangesNothing) {
  ASSERT_TRUE(manager.switchControllers({"bravo_velocity", "eca_piston_position"}, {}, 0.0));
  const int joint1 = joints.hardware.findJoint("bravo_joint1");
  ASSERT_EQ(joints.hardware.claimedInterface(joint1), CommandInterface::kVelocity);

  // The trajectory controller wants the Bravo joints the velocity one holds.
  const auto refused = manager.switchControllers({"eca_velocity", "bravo_trajectory"}, {}, 1.0);
  EXPECT_FALSE(refused.ok);
  EXPECT_THAT(refused.error, HasSubstr("'bravo_velocity' and 'bravo_trajectory' both command"));
  EXPECT_THAT(refused.error, HasSubstr("bravo_joint1"));
  const std::vector<std::string> before = {"bravo_velocity", "eca_piston_position"};
  EXPECT_EQ(manager.runningControllers(), before);
  EXPECT_FALSE(manager.isRunning("eca_velocity"));  // the harmless half did not start either
  EXPECT_EQ(joints.hardware.claimedInterface(joints.hardware.findJoint("eca_joint1")),
            std::nullopt);

  // Two conflicting controllers started together are refused as well.
  const auto both = manager.switchControllers({"eca_velocity", "eca_trajectory"}, {}, 1.0);
  EXPECT_FALSE(both.ok);
  EXPECT_THAT(both.error, HasSubstr("eca_joint1"));
  EXPECT_EQ(manager.runningControllers(), before);

  // Handing the joints over in one switch is fine.
  ASSERT_TRUE(manager.switchControllers({"bravo_trajectory"}, {"bravo_velocity"}, 2.0));
  const std::vector<std::string> after = {"eca_piston_position", "bravo_trajectory"};
  EXPECT_EQ(manager.runningControllers(), after);
  EXPECT_EQ(joints.hardware.claimedInterface(joint1), CommandInterface::kVelocity);
}

TEST_F(ControllerManagerTest, RefusesUnknownNamesAsAWhole) {
  const auto r = manager.switchControllers({"eca_velocity", "bravo_speed"}, {}, 0.0);
  EXPECT_FALSE(r.ok);
  EXPECT_THAT(r.error, HasSubstr("unknown controller 'bravo_speed'"));
  EXPECT_THAT(r.error, HasSubstr("bravo_velocity"));  // lists what is loaded
  EXPECT_TRUE(manager.runningControllers().empty());

  ASSERT_TRUE(manager.switchControllers({"eca_velocity"}, {}, 0.0));
  const auto stop_unknown = manager.switchControllers({}, {"eca_velocity", "ghost"}, 0.0);
  EXPECT_FALSE(stop_unknown.ok);
  EXPECT_TRUE(manager.isRunning("eca_velocity"));
}

TEST_F(ControllerManagerTest, RefusesInconsistentRequests) {
  ASSERT_TRUE(manager.switchControllers({"eca_velocity"}, {}, 0.0));
  EXPECT_THAT(manager.switchControllers({}, {"bravo_velocity"}, 0.0).error,
              HasSubstr("cannot stop 'bravo_velocity': it is not running"));
  EXPECT_THAT(manager.switchControllers({"eca_velocity"}, {}, 0.0).error,
              HasSubstr("cannot start 'eca_velocity': it is already running"));
  EXPECT_THAT(manager.switchControllers({"bravo_velocity", "bravo_velocity"}, {}, 0.0).error,
              HasSubstr("listed twice"));
  const std::vector<std::string> running = {"eca_velocity"};
  EXPECT_EQ(manager.runningControllers(), running);
}

// Records starting/update/stopping into a shared log.
class Recorder final : public Controller {
 public:
  static constexpr const char* kType = "Recorder";
  Recorder(std::string name, int joint, std::vector<std::string>& log)
      : Controller(std::move(name)), log_(log) {
    if (joint >= 0) {
      addClaim(joint, CommandInterface::kVelocity);
    }
  }
  const char* type() const noexcept override { return kType; }
  void starting(double) noexcept override { log_.push_back("start " + name()); }
  void update(double, double) noexcept override { ++updates; }
  void stopping(double) noexcept override { log_.push_back("stop " + name()); }
  int updates = 0;

 private:
  std::vector<std::string>& log_;
};

TEST(ControllerManager, StopsThenStartsInTheOrderGiven) {
  const Model& model = testing::girona1000();
  testing::FakeJoints joints(model);
  ControllerManager manager(model, joints.hardware);
  std::vector<std::string> log;
  auto add = [&](const std::string& name, int joint) -> Recorder& {
    return static_cast<Recorder&>(
        manager.addController(std::make_unique<Recorder>(name, joint, log)));
  };
  Recorder& a = add("a", 0);
  Recorder& b = add("b", 1);
  add("c", 2);
  add("d", 3);
  EXPECT_THROW(add("a", 5), std::invalid_argument);

  ASSERT_TRUE(manager.switchControllers({"c", "a", "b"}, {}, 0.0));
  ASSERT_TRUE(manager.switchControllers({"d", "a"}, {"b", "a", "c"}, 1.0));  // a restarts
  const std::vector<std::string> expected = {"start c", "start a", "start b", "stop b",
                                             "stop a",  "stop c",  "start d", "start a"};
  EXPECT_EQ(log, expected);
  const std::vector<std::string> running = {"d", "a"};
  EXPECT_EQ(manager.runningControllers(), running);
  manager.update(2.0, 0.01);
  EXPECT_EQ(a.updates, 1);
  EXPECT_EQ(b.updates, 0);
  EXPECT_EQ(joints.hardware.claimedInterface(1), std::nullopt);
  EXPECT_EQ(joints.hardware.claimedInterface(3), CommandInterface::kVelocity);
}

TEST_F(ControllerManagerTest, UpdateAndAcceptedSwitchesDoNotAllocate) {
  const std::vector<std::string> arms = {"bravo_trajectory", "eca_velocity", "eca_piston_position"};
  const std::vector<std::string> none;
  const std::vector<std::string> to_velocity = {"bravo_velocity"};
  const std::vector<std::string> to_trajectory = {"bravo_trajectory"};
  ASSERT_TRUE(manager.switchControllers(arms, none, 0.0));
  testing::AllocationCounter counter;
  for (int i = 0; i < 200; ++i) {
    if (i % 50 == 25) {
      EXPECT_TRUE(manager.switchControllers(to_velocity, to_trajectory, 0.01 * i));
    } else if (i % 50 == 0 && i > 0) {
      EXPECT_TRUE(manager.switchControllers(to_trajectory, to_velocity, 0.01 * i));
    }
    manager.update(0.01 * i, 0.01);
    joints.step(0.01);
  }
  EXPECT_EQ(counter.count(), 0U);
}

std::string errorOf(ControllerManager& manager, const std::string& yaml) {
  try {
    manager.loadControllers(ConfigNode::parse(yaml, "ctl.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ControllerManager, ConfigErrorsNameFileLineAndKeyAndAddNothing) {
  const Model& model = testing::girona1000();
  testing::FakeJoints joints(model);
  ControllerManager manager(model, joints.hardware);
  const std::string good =
      "controllers:\n"
      "  arm:\n"
      "    type: JointGroupVelocityController\n"
      "    joints: [bravo_joint1, bravo_joint2]\n";
  const auto type = errorOf(manager, good +
                                         "  other:\n"
                                         "    type: JointEffortController\n"
                                         "    joints: [eca_joint1]\n");
  EXPECT_THAT(type, HasSubstr("ctl.yaml:6:"));
  EXPECT_THAT(type, HasSubstr("controllers.other.type"));
  EXPECT_THAT(type, HasSubstr("unknown controller type 'JointEffortController'"));
  EXPECT_TRUE(manager.controllerNames().empty());  // "arm" was valid but is not added

  const auto joint = errorOf(manager, good +
                                          "  other:\n"
                                          "    type: JointGroupVelocityController\n"
                                          "    joints: [eca_joint1, eca_joint9]\n");
  EXPECT_THAT(joint, HasSubstr("ctl.yaml:7:"));
  EXPECT_THAT(joint, HasSubstr("controllers.other.joints[1]"));
  EXPECT_THAT(joint, HasSubstr("'eca_joint9' is not a movable joint"));

  const auto gains = errorOf(manager,
                             "controllers:\n"
                             "  traj:\n"
                             "    type: JointTrajectoryController\n"
                             "    joints: [eca_joint1, eca_joint2]\n"
                             "    gains:\n"
                             "      eca_joint1: {p: 1, i: 0, d: 0, i_clamp: 0}\n"
                             "    constraints:\n"
                             "      goal_time: 1\n"
                             "      stopped_velocity_tolerance: 0.01\n"
                             "      eca_joint1: {trajectory: 0.1, goal: 0.1}\n"
                             "      eca_joint2: {trajectory: 0.1, goal: 0.1}\n");
  EXPECT_THAT(gains, HasSubstr("ctl.yaml:6:"));
  EXPECT_THAT(gains, HasSubstr("missing required key 'eca_joint2'"));

  const auto piston = errorOf(manager,
                              "controllers:\n"
                              "  piston:\n"
                              "    type: JointPositionController\n"
                              "    joint: eca_piston\n"
                              "    interface: position\n"
                              "    tolerance: 0.002\n"
                              "    gains: {p: 1, i: 0, d: 0, i_clamp: 0}\n");
  EXPECT_THAT(piston, HasSubstr("ctl.yaml:7:"));
  EXPECT_THAT(piston, HasSubstr("unknown key 'gains'"));

  ASSERT_EQ(errorOf(manager, good), "");
  const auto twice = errorOf(manager, good);
  EXPECT_THAT(twice, HasSubstr("ctl.yaml:3:"));
  EXPECT_THAT(twice, HasSubstr("a controller called 'arm' is already loaded"));
}

}  // namespace
}  // namespace uvms
