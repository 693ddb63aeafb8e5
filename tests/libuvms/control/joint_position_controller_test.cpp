#include "libuvms/control/joint_position_controller.hpp"

#include <gtest/gtest.h>

#include "libuvms/control/controller_manager.hpp"
#include "tests/libuvms/control/fake_joints.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

constexpr double kDt = 0.01;

struct JointPositionControllerTest : ::testing::Test {
  JointPositionControllerTest() {
    manager.loadControllers(UVMS_SOURCE_DIR "/apps/config/girona1000_controllers.yaml");
    joints.set("eca_piston", 0.01);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i) {
      manager.update(now, kDt);
      joints.step(kDt);
      now += kDt;
    }
  }
  const Model& model = testing::girona1000();
  testing::FakeJoints joints{model};
  ControllerManager manager{model, joints.hardware};
  double now = 0.0;
};

TEST_F(JointPositionControllerTest, ExtendsThePistonThroughThePositionInterface) {
  auto& piston = manager.get<JointPositionController>("eca_piston_position");
  ASSERT_TRUE(manager.switchControllers({"eca_piston_position"}, {}, now));
  EXPECT_DOUBLE_EQ(piston.setpoint(), 0.01);  // starts by holding where it is
  EXPECT_TRUE(piston.atSetpoint());
  EXPECT_TRUE(piston.setSetpoint(0.08));
  EXPECT_FALSE(piston.atSetpoint());
  run(0.1);
  EXPECT_EQ(
      joints.hardware.command(joints.hardware.findJoint("eca_piston"), CommandInterface::kPosition),
      0.08);
  // The device servos at its own 0.02 m/s: 70 mm take 3.5 s.
  run(3.0);
  EXPECT_FALSE(piston.atSetpoint());
  run(1.0);
  EXPECT_TRUE(piston.atSetpoint());
  EXPECT_NEAR(joints.position("eca_piston"), 0.08, 1e-12);
  // Outside [0, 0.08] m or not a number: refused, setpoint kept.
  EXPECT_FALSE(piston.setSetpoint(0.09));
  EXPECT_FALSE(piston.setSetpoint(-0.001));
  EXPECT_FALSE(piston.setSetpoint(std::nan("")));
  EXPECT_DOUBLE_EQ(piston.setpoint(), 0.08);
}

TEST_F(JointPositionControllerTest, VelocityInterfaceRunsAPidWithinTheVelocityLimit) {
  auto& piston = static_cast<JointPositionController&>(
      manager.addController(std::make_unique<JointPositionController>(
          "piston_by_velocity", "eca_piston", CommandInterface::kVelocity,
          PidGains{2.0, 0.0, 0.0, 0.0}, 0.001, model, joints.hardware)));
  ASSERT_TRUE(manager.switchControllers({"piston_by_velocity"}, {}, now));
  ASSERT_TRUE(piston.setSetpoint(0.0));
  run(kDt);
  // 10 mm error times p = 2 asks for 0.02 m/s: exactly the limit.
  EXPECT_NEAR(
      joints.hardware.command(joints.hardware.findJoint("eca_piston"), CommandInterface::kVelocity),
      -0.02, 1e-12);
  ASSERT_TRUE(piston.setSetpoint(0.08));
  run(kDt);
  EXPECT_DOUBLE_EQ(
      joints.hardware.command(joints.hardware.findJoint("eca_piston"), CommandInterface::kVelocity),
      0.02);  // clamped
  run(10.0);
  EXPECT_TRUE(piston.atSetpoint());
  EXPECT_NEAR(joints.position("eca_piston"), 0.08, 1e-4);
  ASSERT_TRUE(manager.switchControllers({}, {"piston_by_velocity"}, now));
  EXPECT_EQ(
      joints.hardware.command(joints.hardware.findJoint("eca_piston"), CommandInterface::kVelocity),
      0.0);
}

TEST_F(JointPositionControllerTest, UpdateDoesNotAllocate) {
  auto& piston = manager.get<JointPositionController>("eca_piston_position");
  ASSERT_TRUE(manager.switchControllers({"eca_piston_position"}, {}, now));
  testing::AllocationCounter counter;
  for (int i = 0; i < 300; ++i) {
    EXPECT_TRUE(piston.setSetpoint(0.0002 * i));
    manager.update(now, kDt);
    joints.step(kDt);
  }
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace uvms
