// The joints list every joint device reads: order kept, limits from the
// Model, and each malformed entry refused naming file, line and key.

#include "drivers/common/device_joint_config.hpp"

#include <string>

#include <gtest/gtest.h>

#include "tests/support/random_configuration.hpp"

namespace uvms::drivers {
namespace {

const DeviceJointRules kRules{"node_id", 1, 127, 1.0, true, {"counts_per_unit"}};

std::vector<DeviceJointConfig> read(const std::string& yaml,
                                    const DeviceJointRules& rules = kRules) {
  return readDeviceJoints(ConfigNode::parse(yaml, "device.yaml"), uvms::testing::girona1000(),
                          rules);
}

void expectError(const std::string& yaml, const std::string& fragment,
                 const DeviceJointRules& rules = kRules) {
  try {
    read(yaml, rules);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("device.yaml:"), std::string::npos) << e.what();
  }
}

TEST(DeviceJointConfig, KeepsTheListedOrderWithTheModelsLimits) {
  const auto joints = read(R"(
joints:
  - {name: eca_joint3, node_id: 9, direction: -1, offset: 0.25, counts_per_unit: 5}
  - {name: eca_joint1, node_id: 4}
)");
  ASSERT_EQ(joints.size(), 2U);
  EXPECT_EQ(joints[0].name, "eca_joint3");
  EXPECT_EQ(joints[0].id, 9);
  EXPECT_EQ(joints[0].direction, -1.0);
  EXPECT_EQ(joints[0].offset, 0.25);
  EXPECT_EQ(joints[1].name, "eca_joint1");
  EXPECT_EQ(joints[1].id, 4);
  EXPECT_EQ(joints[1].direction, 1.0);
  EXPECT_EQ(joints[1].offset, 0.0);
  const Model& model = uvms::testing::girona1000();
  const Joint& eca3 = model.joints[static_cast<std::size_t>(model.findJoint("eca_joint3"))];
  EXPECT_EQ(joints[0].lower, eca3.lower);
  EXPECT_EQ(joints[0].upper, eca3.upper);
  EXPECT_EQ(joints[0].velocity_limit, eca3.velocity_limit);
  EXPECT_LT(eca3.lower, eca3.upper);
}

TEST(DeviceJointConfig, RefusesBadEntriesNamingTheKey) {
  expectError("joints: [{name: eca_joint9, node_id: 1}]", "no joint 'eca_joint9'");
  expectError("joints: [{name: eca_piston, node_id: 1}]", "not revolute");
  expectError("joints: [{name: eca_piston_to_magnet, node_id: 1}]", "is fixed",
              DeviceJointRules{"node_id", 1, 127, 1.0, false, {}});
  expectError("joints: [{name: eca_joint1, node_id: 1}, {name: eca_joint1, node_id: 2}]",
              "listed twice");
  expectError("joints: [{name: eca_joint1, node_id: 1}, {name: eca_joint2, node_id: 1}]",
              "node_id 1 used twice");
  expectError("joints: [{name: eca_joint1, node_id: 128}]", "node_id");
  expectError("joints: [{name: eca_joint1, node_id: 1.5}]", "node_id");
  expectError("joints: [{name: eca_joint1, node_id: 1, direction: 0.5}]", "expected 1 or -1");
  expectError("joints: [{name: eca_joint1, node_id: 1, offset: 1.5}]", "offset");
  expectError("joints: [{name: eca_joint1, node_id: 1, device_id: 1}]", "device_id");
  expectError("joints: []", "at least one joint");
}

TEST(DeviceJointConfig, PrismaticJointsWhereTheDriverAllowsThem) {
  const auto joints =
      read("joints: [{name: eca_piston, node_id: 5}]", {"node_id", 1, 127, 1.0, false, {}});
  ASSERT_EQ(joints.size(), 1U);
  EXPECT_EQ(joints[0].name, "eca_piston");
}

}  // namespace
}  // namespace uvms::drivers
