#include "libuvms/tp/joint_limit_task.hpp"

#include <gtest/gtest.h>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "tests/libuvms/tp/tp_test_support.hpp"

namespace uvms {
namespace {

using testing::girona1000;

// eca_joint2 has limits [-1.8, 0.6] (girona1000.urdf): with a 0.1 band and
// 0.05 hysteresis it becomes a candidate below -1.7 and stops being one above -1.65.
class JointLimitTaskTest : public ::testing::Test {
 protected:
  JointLimitTaskTest()
      : model_(girona1000()),
        hierarchy_(testing::hierarchyFromTasks(
            "  - {name: limits, type: joint_limits, joints: [eca_joint2], enabled: true,\n"
            "     gain: 2.0, activation_margin: 0.1, hysteresis: 0.05, release_velocity: 0.02}\n")),
        task_(static_cast<const JointLimitTask&>(hierarchy_.task(0))),
        joint_(model_.joints[model_.findJoint("eca_joint2")]),
        data_(model_) {}

  void at(double q_joint) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model_.nq);
    q[joint_.q_index] = q_joint;
    forwardKinematics(model_, data_, Eigen::Isometry3d::Identity(), q);
    task_.updateBoundary(context(), state_);
  }
  TaskContext context() const { return {model_, data_, nu_}; }

  const Model& model_;
  TaskHierarchy hierarchy_;
  const JointLimitTask& task_;
  const Joint& joint_;
  Data data_;
  Eigen::Matrix<double, 6, 1> nu_ = Eigen::Matrix<double, 6, 1>::Zero();
  JointLimitState state_;
};

TEST_F(JointLimitTaskTest, EntersTheBandAndLeavesWithHysteresis) {
  at(-1.69);
  EXPECT_EQ(state_.side[0], LimitSide::kNone);
  at(-1.71);
  EXPECT_EQ(state_.side[0], LimitSide::kLower);
  at(-1.68);  // back out of the band but not past the hysteresis: still a candidate
  EXPECT_EQ(state_.side[0], LimitSide::kLower);
  at(-1.64);
  EXPECT_EQ(state_.side[0], LimitSide::kNone);
  at(0.51);
  EXPECT_EQ(state_.side[0], LimitSide::kUpper);
}

TEST_F(JointLimitTaskTest, ErrorAndReferencePointBackToTheBandEdge) {
  at(-1.75);
  TaskEvaluation out(model_.nv);
  task_.evaluate(context(), TaskSetpoint{}, out);
  EXPECT_NEAR(out.error[0], 0.05, 1e-12);         // edge -1.7 minus q
  EXPECT_NEAR(out.sigma_dot_ref[0], 0.1, 1e-12);  // gain 2
  EXPECT_FALSE(out.within_tolerance);
  EXPECT_EQ(out.jacobian(0, joint_.zeta_index), 1.0);
  at(0.0);
  task_.evaluate(context(), TaskSetpoint{}, out);
  EXPECT_EQ(out.error[0], 0.0);
  EXPECT_TRUE(out.within_tolerance);
}

TEST_F(JointLimitTaskTest, ReleasedOnlyWhenTheSolutionMovesTheJointInside) {
  at(-1.75);
  VelocityVector zeta = VelocityVector::Zero(model_.nv);
  zeta[joint_.zeta_index] = -0.01;  // towards the lower limit
  EXPECT_FALSE(task_.releases(0, model_, state_, zeta));
  zeta[joint_.zeta_index] = 0.01;  // inside, fast enough for a row not applied before
  EXPECT_TRUE(task_.releases(0, model_, state_, zeta));
  // A row applied on the previous tick needs release_velocity (0.02) inwards.
  state_.applied[0] = true;
  EXPECT_FALSE(task_.releases(0, model_, state_, zeta));
  zeta[joint_.zeta_index] = 0.03;
  EXPECT_TRUE(task_.releases(0, model_, state_, zeta));
}

}  // namespace
}  // namespace uvms
