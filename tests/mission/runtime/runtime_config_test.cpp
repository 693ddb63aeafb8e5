// Names in the vehicle's YAML are resolved when the control stack is built:
// renaming a task or a joint in one file without the others is refused at
// load with the file, line and key, and reordering an arm's joints in a
// controller is harmless.

#include "mission/runtime/runtime_config.hpp"

#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "mission/runtime/control_pipeline.hpp"
#include "tests/mission/runtime/scripted_devices.hpp"

namespace uvms::mission {
namespace {

constexpr const char* kVehicle = UVMS_SOURCE_DIR "/apps/config/girona1000.yaml";

RuntimeConfig withOverrides(const std::vector<std::string>& assignments) {
  const ConfigOverrides overrides(assignments, runtimeConfigScopes());
  return loadRuntimeConfig(overrides.loadFile(kVehicle, ""), overrides);
}

/// The ConfigError message building the pipeline with `assignments` gives.
std::string loadError(const std::vector<std::string>& assignments) {
  testing::ScriptedVehicle vehicle;
  try {
    ControlPipeline pipeline(withOverrides(assignments), vehicle.devices());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RuntimeConfig, ARoleNamingAMissingTaskIsRefusedAtItsKey) {
  const std::string error = loadError({"roles.tasks.probe_pose=bravo_ee_pos"});
  EXPECT_NE(error.find("girona1000.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("roles.tasks.probe_pose"), std::string::npos) << error;
  EXPECT_NE(error.find("no task 'bravo_ee_pos'"), std::string::npos) << error;
}

// The hierarchy's file renames its task: the roles still name the old one.
TEST(RuntimeConfig, RenamingATaskInTheHierarchyAloneIsRefused) {
  const std::string error = loadError({"task_priority.tasks.2.name=heading"});
  EXPECT_NE(error.find("roles.tasks.vehicle_heading"), std::string::npos) << error;
  EXPECT_NE(error.find("no task 'auv_heading'"), std::string::npos) << error;
}

TEST(RuntimeConfig, ARoleOfTheWrongTypeIsRefused) {
  const std::string error = loadError({"roles.tasks.vehicle_velocity=auv_position"});
  EXPECT_NE(error.find("roles.tasks.vehicle_velocity"), std::string::npos) << error;
  EXPECT_NE(error.find("not a vehicle_velocity task"), std::string::npos) << error;
}

TEST(RuntimeConfig, UnknownControllersAndPistonJointsAreRefusedAtTheirKeys) {
  std::string error = loadError({"roles.arms.bravo.trajectory_controller=bravo_traj"});
  EXPECT_NE(error.find("roles.arms.bravo.trajectory_controller"), std::string::npos) << error;
  error = loadError({"roles.arms.eca.velocity_controller=eca_trajectory"});
  EXPECT_NE(error.find("is not a JointGroupVelocityController"), std::string::npos) << error;
  error = loadError({"roles.piston.joint=eca_joint9"});
  EXPECT_NE(error.find("roles.piston.joint"), std::string::npos) << error;
  error = loadError({"roles.startup_controllers.0=eca_vel"});
  EXPECT_NE(error.find("roles.startup_controllers"), std::string::npos) << error;
}

// A controller naming a joint the model does not have.
TEST(RuntimeConfig, RenamingAJointInAControllerAloneIsRefused) {
  const std::string error = loadError({"controllers.controllers.bravo_velocity.joints.5=wrist"});
  EXPECT_NE(error.find("girona1000_controllers.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("wrist"), std::string::npos) << error;
}

// The Bravo's velocity controller lists its joints backwards: each joint
// still takes its own column of zeta, so the arm moves exactly as before.
TEST(RuntimeConfig, ReorderingAnArmsJointsInItsControllerIsHarmless) {
  const auto bravoVelocities = [](const std::vector<std::string>& assignments) {
    testing::ScriptedVehicle vehicle;
    ControlPipeline pipeline(withOverrides(assignments), vehicle.devices());
    vehicle.navigation.sample_.position << 10.0, 5.0, 8.0;
    pipeline.startDevices(0.0);
    pipeline.start(0.0);
    TaskPrioritySolver& solver = pipeline.taskPriority().solver();
    const uvms::TaskId probe = pipeline.taskPriority().roles().probe_pose;
    pipeline.tick(0.01);
    const Eigen::Isometry3d tip =
        pipeline.data().oMf[static_cast<std::size_t>(pipeline.model().roleFrame("probe_tip"))];
    EXPECT_EQ(solver.setSetpoint(probe, tip * Eigen::Translation3d(0.05, -0.03, 0.02)),
              CommandResult::kOk);
    EXPECT_EQ(solver.setEnabled(probe, true), CommandResult::kOk);
    solver.completeTransitions();
    pipeline.tick(0.02);
    return Eigen::VectorXd(vehicle.bravo.velocity);
  };
  const Eigen::VectorXd in_order = bravoVelocities({});
  const Eigen::VectorXd reversed = bravoVelocities(
      {"controllers.controllers.bravo_velocity.joints=[bravo_joint6, bravo_joint5, bravo_joint4, "
       "bravo_joint3, bravo_joint2, bravo_joint1]"});
  ASSERT_GT(in_order.cwiseAbs().maxCoeff(), 1e-4);  // the arm does move
  EXPECT_LT((in_order - reversed).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace uvms::mission
