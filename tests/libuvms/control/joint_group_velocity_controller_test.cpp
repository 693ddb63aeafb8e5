#include "libuvms/control/joint_group_velocity_controller.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libuvms/control/controller_manager.hpp"
#include "tests/libuvms/control/fake_joints.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

struct JointGroupVelocityControllerTest : ::testing::Test {
  JointGroupVelocityControllerTest() {
    EXPECT_TRUE(manager.switchControllers({"bravo_velocity"}, {}, 0.0));
  }
  double command(const std::string& joint) const {
    return joints.hardware.command(joints.hardware.findJoint(joint), CommandInterface::kVelocity);
  }
  static ControllerManager& loaded(ControllerManager& manager) {
    manager.loadControllers(UVMS_SOURCE_DIR "/apps/config/girona1000_controllers.yaml");
    return manager;
  }

  const Model& model = testing::girona1000();
  testing::FakeJoints joints{model};
  ControllerManager manager{model, joints.hardware};
  JointGroupVelocityController& bravo =
      loaded(manager).get<JointGroupVelocityController>("bravo_velocity");
};

TEST_F(JointGroupVelocityControllerTest, ForwardsClampedSetpoints) {
  Eigen::VectorXd v(6);
  v << 0.1, -0.2, 0.3, -0.4, 0.9, -3.0;  // the URDF limits the Bravo to 0.5 rad/s
  EXPECT_TRUE(bravo.setCommand(v));
  manager.update(0.0, 0.01);
  EXPECT_EQ(command("bravo_joint1"), 0.1);
  EXPECT_EQ(command("bravo_joint4"), -0.4);
  EXPECT_EQ(command("bravo_joint5"), 0.5);
  EXPECT_EQ(command("bravo_joint6"), -0.5);
  joints.step(1.0);
  EXPECT_NEAR(joints.position("bravo_joint1"), 0.1, 1e-12);
}

TEST_F(JointGroupVelocityControllerTest, TakesItsColumnsOfTheTaskPriorityOutput) {
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(model.nv);
  const int first = model.arm("bravo").first_zeta;
  for (int j = 0; j < 6; ++j) {
    zeta[first + j] = 0.01 * (j + 1);
  }
  zeta.head(10).setConstant(0.4);  // vehicle and ECA columns: not ours
  EXPECT_TRUE(bravo.setCommandFromZeta(zeta));
  manager.update(0.0, 0.01);
  EXPECT_DOUBLE_EQ(command("bravo_joint1"), 0.01);
  EXPECT_DOUBLE_EQ(command("bravo_joint6"), 0.06);
  EXPECT_EQ(command("eca_joint1"), 0.0);
}

TEST_F(JointGroupVelocityControllerTest, RejectsBadSetpointsByStopping) {
  Eigen::VectorXd v = Eigen::VectorXd::Constant(6, 0.2);
  ASSERT_TRUE(bravo.setCommand(v));
  v[3] = std::nan("");
  EXPECT_FALSE(bravo.setCommand(v));
  manager.update(0.0, 0.01);
  EXPECT_EQ(command("bravo_joint1"), 0.0);
  ASSERT_TRUE(bravo.setCommand(Eigen::VectorXd::Constant(6, 0.2)));
  EXPECT_FALSE(bravo.setCommand(Eigen::VectorXd::Constant(5, 0.2)));
  EXPECT_EQ(bravo.command().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_FALSE(bravo.setCommandFromZeta(Eigen::VectorXd::Zero(3)));
}

TEST_F(JointGroupVelocityControllerTest, StoppingAndStartingCommandRest) {
  ASSERT_TRUE(bravo.setCommand(Eigen::VectorXd::Constant(6, 0.2)));
  manager.update(0.0, 0.01);
  ASSERT_TRUE(manager.switchControllers({}, {"bravo_velocity"}, 0.0));
  EXPECT_EQ(command("bravo_joint2"), 0.0);
  ASSERT_TRUE(manager.switchControllers({"bravo_velocity"}, {}, 0.0));
  manager.update(0.01, 0.01);
  EXPECT_EQ(command("bravo_joint2"), 0.0);  // an old setpoint does not come back
}

TEST_F(JointGroupVelocityControllerTest, DoesNotAllocate) {
  Eigen::VectorXd zeta = Eigen::VectorXd::Zero(model.nv);
  testing::AllocationCounter counter;
  for (int i = 0; i < 500; ++i) {
    zeta[12] = 0.001 * i;
    EXPECT_TRUE(bravo.setCommandFromZeta(zeta));
    manager.update(0.01 * i, 0.01);
  }
  EXPECT_EQ(counter.count(), 0U);
}

TEST(JointGroupVelocityController, RefusesJointsWithoutAVelocityInterface) {
  const Model& model = testing::girona1000();
  HardwareInterface hw;
  hw.registerJoint("eca_piston", {CommandInterface::kPosition});
  EXPECT_THROW(JointGroupVelocityController("p", {"eca_piston"}, model, hw), std::invalid_argument);
  EXPECT_THROW(JointGroupVelocityController("p", {"eca_joint1"}, model, hw), std::invalid_argument);
  EXPECT_THROW(JointGroupVelocityController("p", {"base_link"}, model, hw), std::invalid_argument);
}

}  // namespace
}  // namespace uvms
