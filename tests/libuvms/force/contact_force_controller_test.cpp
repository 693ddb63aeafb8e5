#include "libuvms/force/contact_force_controller.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "libuvms/kinematics/forward_kinematics.hpp"
#include "tests/libuvms/force/ft_test_support.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/random_configuration.hpp"

namespace uvms {
namespace {

constexpr double kDt = 0.01;

ForceConfig defaults() {
  return ForceConfig::loadFile(UVMS_SOURCE_DIR "/apps/config/force.yaml");
}

class ContactForceControllerTest : public ::testing::Test {
 protected:
  ContactForceControllerTest() : model_(testing::girona1000()), data_(model_) {
    std::mt19937 rng(17);
    const auto c = testing::randomConfiguration(model_, rng);
    forwardKinematics(model_, data_, c.vehicle_pose, c.q);
  }
  const Eigen::Isometry3d& tip() const { return data_.oMf[model_.roleFrame("probe_tip")]; }
  /// Starts a 15 N touch and presses the tip with `F` for 1 s.
  ContactForceOutput press(ContactForceController& controller, const Eigen::Vector3d& F) {
    controller.startTouch((Wrench() << 0, 0, 15, 0, 0, 0).finished());
    ContactForceOutput out;
    for (int i = 0; i < 100; ++i) {
      out = controller.update(data_, reading(-F), tip(), kDt);
    }
    return out;
  }
  /// Tares on unloaded readings (tool weight only).
  void tare(ContactForceController& controller) {
    controller.requestTare();
    for (int i = 0; i < config_.ft_processing.tare_samples; ++i) {
      EXPECT_EQ(controller.update(data_, reading({0, 0, 0}), tip(), kDt).contact.status,
                FtStatus::kOk);
    }
  }
  Wrench reading(const Eigen::Vector3d& on_tip) const {
    return testing::sensorReading(probe_, data_.oMf[model_.roleFrame("ft_sensor")], on_tip,
                                  config_.ft_processing.tool.volume, Wrench::Zero());
  }

  const Model& model_;
  Data data_;
  ForceConfig config_ = defaults();
  testing::ProbeGeometry probe_ = testing::girona1000Probe(model_);
};

TEST_F(ContactForceControllerTest, NoFeedforwardOutOfContact) {
  ContactForceController controller(model_, config_);
  Eigen::Isometry3d desired = tip();
  desired.translation() += 0.1 * tip().linear().col(2);
  for (int i = 0; i < 50; ++i) {
    const ContactForceOutput& out = controller.update(data_, reading({0, 0, 0}), desired, kDt);
    EXPECT_FALSE(out.admittance.in_contact);
    EXPECT_EQ(out.feedforward, Wrench::Zero());
    EXPECT_EQ(out.attachment_load, Wrench::Zero());
  }
}

TEST_F(ContactForceControllerTest, PressingGivesTheReactionFeedforwardInTheBodyFrame) {
  config_.feedforward.compensation_factor = 0.5;
  ContactForceController controller(model_, config_);
  tare(controller);
  ASSERT_TRUE(controller.ftProcessor().tared());
  // The probe presses 15 N along its axis: the surface pushes back on the tip.
  const Eigen::Vector3d F = 15.0 * tip().linear().col(2);
  const ContactForceOutput out = press(controller, F);
  ASSERT_TRUE(out.admittance.in_contact);
  EXPECT_EQ(out.contact.status, FtStatus::kOk);
  // Half of F at the body origin and half of (p_t - p_b) x F, in body axes.
  const Eigen::Isometry3d& body = data_.oMf[0];
  const Eigen::Matrix3d Rt = body.linear().transpose();
  Wrench expected;
  expected.head<3>() = 0.5 * Rt * F;
  expected.tail<3>() = 0.5 * Rt * (tip().translation() - body.translation()).cross(F);
  EXPECT_LT((out.feedforward - expected).norm(), 1e-6) << out.feedforward.transpose();
  // Half of the reaction's moment about the magnet is left on it.
  const Eigen::Vector3d magnet = data_.oMf[model_.roleFrame("magnet")].translation();
  const Eigen::Vector3d reaction_moment = (tip().translation() - magnet).cross(-F);
  EXPECT_LT((out.attachment_load.tail<3>() - 0.5 * reaction_moment).norm(), 1e-6);
  EXPECT_LT((out.attachment_load.head<3>() + 0.5 * F).norm(), 1e-6);
}

TEST_F(ContactForceControllerTest, TheMissionsFactorReplacesTheConfiguredOne) {
  ASSERT_EQ(config_.feedforward.compensation_factor, 1.0);
  ContactForceController controller(model_, config_);
  controller.setCompensationFactor(0.0);
  EXPECT_EQ(controller.compensationFactor(), 0.0);
  tare(controller);
  const Eigen::Vector3d F = 15.0 * tip().linear().col(2);
  const ContactForceOutput out = press(controller, F);
  ASSERT_TRUE(out.admittance.in_contact);
  EXPECT_EQ(out.feedforward, Wrench::Zero());
  // Uncompensated, the magnet carries the whole reaction (the detachment the
  // paper's feed-forward prevents).
  const Eigen::Vector3d magnet = data_.oMf[model_.roleFrame("magnet")].translation();
  EXPECT_LT((out.attachment_load.tail<3>() - (tip().translation() - magnet).cross(-F)).norm(),
            1e-3);
  EXPECT_THROW(controller.setCompensationFactor(1.5), std::invalid_argument);
  EXPECT_THROW(controller.setCompensationFactor(std::nan("")), std::invalid_argument);
  EXPECT_EQ(controller.compensationFactor(), 0.0);
}

TEST_F(ContactForceControllerTest, TickAllocatesNothing) {
  ContactForceController controller(model_, config_);
  controller.requestTare();
  const Eigen::Vector3d F = 15.0 * tip().linear().col(2);
  testing::AllocationCounter counter;
  for (int i = 0; i < 300; ++i) {
    EXPECT_NE(controller
                  .update(data_, reading(i > 100 ? Eigen::Vector3d(-F) : Eigen::Vector3d::Zero()),
                          tip(), kDt)
                  .contact.status,
              FtStatus::kNonFinite);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(controller.output().admittance.in_contact);
}

TEST(ContactForceController, MissingRoleIsNamed) {
  const char* urdf = R"(<robot name="r">
  <link name="base"/><link name="l1"/><link name="sensor"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="s" type="fixed"><parent link="l1"/><child link="sensor"/></joint>
  <joint name="t" type="fixed"><parent link="sensor"/><child link="tip"/></joint>
</robot>)";
  const char* config = R"(base_frame: base
controlled_vehicle_dofs: [surge]
arms: [{name: arm, base_frame: base, tool_frame: tip, joints: [j1]}]
frames: {ft_sensor: sensor, probe_tip: tip}
)";
  const Model model = buildModelFromText(urdf, "r.urdf", config, "r.yaml");
  try {
    ContactForceController controller(model, defaults());
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("magnet"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uvms
