#include "libuvms/tp/vehicle_velocity_task.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

using testing::girona1000;

TEST(VehicleVelocityTask, CommandedVelocityPlusGainOnTheMeasuredVelocity) {
  const Model& model = girona1000();
  const TaskHierarchy hierarchy = testing::hierarchyFromTasks(
      "  - {name: v0, type: vehicle_velocity, dofs: [surge, yaw], enabled: true, gain: 0.0,\n"
      "     tolerance: 0.05}\n"
      "  - {name: v2, type: vehicle_velocity, dofs: [surge, yaw], enabled: true, gain: 2.0,\n"
      "     tolerance: 0.05}\n");
  Data data(model);
  forwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq));
  Eigen::Matrix<double, 6, 1> nu;
  nu << 0.1, 0.0, 0.0, 0.0, 0.0, 0.05;
  TaskEvaluation out(model.nv);
  // Commanded: setpoint (-0.2, 0) plus feed-forward (-0.1, 0.02) = (-0.3, 0.02);
  // error against the measured (0.1, 0.05): (-0.4, -0.03).
  for (int i = 0; i < 2; ++i) {
    TaskSetpoint setpoint;
    ASSERT_EQ(hierarchy.task(i).setVector(Eigen::Vector2d(-0.2, 0.0), setpoint),
              CommandResult::kOk);
    ASSERT_EQ(hierarchy.task(i).setFeedForward(Eigen::Vector2d(-0.1, 0.02), setpoint),
              CommandResult::kOk);
    hierarchy.task(i).evaluate({model, data, nu}, setpoint, out);
    EXPECT_LT((out.error - Eigen::Vector2d(-0.4, -0.03)).norm(), 1e-12);
    EXPECT_FALSE(out.within_tolerance);
    EXPECT_EQ(out.jacobian(0, kSurge), 1.0);
    EXPECT_EQ(out.jacobian(1, kYaw), 1.0);
    EXPECT_EQ(out.jacobian.norm(), std::sqrt(2.0));
    // Gain 0: the commanded velocity alone; gain 2: -0.3 + 2 (-0.4), 0.02 + 2 (-0.03).
    const Eigen::Vector2d expected =
        i == 0 ? Eigen::Vector2d(-0.3, 0.02) : Eigen::Vector2d(-1.1, -0.04);
    EXPECT_LT((out.sigma_dot_ref - expected).norm(), 1e-12);
  }
}

TEST(VehicleVelocityTask, TakesTheTwistComponentsOfItsRows) {
  const TaskHierarchy hierarchy = testing::hierarchyFromTasks(
      "  - {name: v, type: vehicle_velocity, dofs: [yaw, surge, heave], enabled: true,\n"
      "     gain: 0.0, tolerance: 0.05}\n");
  const auto& task = static_cast<const VehicleVelocityTask&>(hierarchy.task(0));
  Eigen::Matrix<double, 6, 1> twist;
  twist << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  EXPECT_EQ(Eigen::Vector3d(task.rowsOf(twist)), Eigen::Vector3d(6.0, 1.0, 3.0));
  TaskSetpoint setpoint;
  setpoint.feedforward.setZero(3);
  EXPECT_EQ(task.setFeedForward(Eigen::Vector2d::Zero(), setpoint), CommandResult::kWrongSize);
  EXPECT_EQ(task.setFeedForward(Eigen::Vector3d(0.0, NAN, 0.0), setpoint),
            CommandResult::kNotFinite);
  EXPECT_EQ(setpoint.feedforward, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace uvms
