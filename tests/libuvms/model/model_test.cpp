#include "libuvms/model/model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"

namespace uvms {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kUrdf = UVMS_SOURCE_DIR "/apps/config/girona1000.urdf";
const std::string kConfig = UVMS_SOURCE_DIR "/apps/config/girona1000_model.yaml";

// A vehicle with one two-joint arm and a piston, small enough to break on purpose.
std::string twoLinkUrdf(const std::string& limit_lower = "-1") {
  return R"(<robot name="r">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="rod"/><link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower=")" +
         limit_lower + R"(" upper="1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="p" type="prismatic"><parent link="l2"/><child link="rod"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.1" velocity="0.1" effort="1"/></joint>
  <joint name="t" type="fixed"><parent link="rod"/><child link="tool"/><origin xyz="0.5 0 0"/></joint>
</robot>)";
}

const std::string kTwoLinkConfig = R"(base_frame: base
controlled_vehicle_dofs: [surge, yaw]
arms:
  - name: arm
    base_frame: base
    tool_frame: tool
    joints: [j1, j2]
auxiliary_joints: [p]
frames:
  tool: tool
)";

template <typename Error, typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

TEST(Model, Girona1000HasTheZetaOfTheDesign) {
  const Model model = buildModel(kUrdf, kConfig);
  EXPECT_EQ(model.nv, 16);      // 6 vehicle + 4 ECA + 6 Bravo
  EXPECT_EQ(model.nq, 17 - 6);  // the arm joints plus the piston
  EXPECT_EQ(model.frames[0].name, "base_link");
  EXPECT_THAT(
      std::vector<std::string>(model.velocity_names.begin(), model.velocity_names.begin() + 7),
      ElementsAre("vx", "vy", "vz", "wx", "wy", "wz", "eca_joint1"));
  EXPECT_EQ(model.velocity_names.back(), "bravo_joint6");
  EXPECT_EQ(model.arm("eca").first_zeta, 6);
  EXPECT_EQ(model.arm("bravo").first_zeta, 10);
  const Joint& piston = model.joints[model.findJoint("eca_piston")];
  EXPECT_EQ(piston.type, JointType::kPrismatic);
  EXPECT_EQ(piston.zeta_index, -1);
  EXPECT_EQ(piston.q_index, 10);
  EXPECT_EQ(model.controlled_vehicle_dofs,
            (std::array<bool, 6>{true, true, true, false, false, true}));
  EXPECT_EQ(model.frames[model.roleFrame("probe_tip")].name, "bravo_probe_tip");
}

TEST(Model, FramesAreStoredParentsFirst) {
  const Model model = buildModel(kUrdf, kConfig);
  for (std::size_t f = 1; f < model.frames.size(); ++f) {
    EXPECT_LT(model.frames[f].parent, static_cast<int>(f)) << model.frames[f].name;
  }
}

TEST(Model, SupportingJointsAreTheChainToTheFrame) {
  const Model model = buildModelFromText(twoLinkUrdf(), "r.urdf", kTwoLinkConfig, "c.yaml");
  const auto& tool = model.frames[model.findFrame("tool")];
  ASSERT_EQ(tool.supporting_joints.size(), 3U);
  EXPECT_EQ(model.joints[tool.supporting_joints[0]].name, "j1");
  EXPECT_EQ(model.joints[tool.supporting_joints[2]].name, "p");
}

TEST(Model, AncestryFollowsTheParentsToTheBase) {
  const Model model = buildModelFromText(twoLinkUrdf(), "r.urdf", kTwoLinkConfig, "c.yaml");
  const int base = model.findFrame("base"), l1 = model.findFrame("l1"), l2 = model.findFrame("l2"),
            tool = model.findFrame("tool");
  EXPECT_TRUE(isAncestor(model, base, tool));
  EXPECT_TRUE(isAncestor(model, l1, tool));
  EXPECT_TRUE(isAncestor(model, tool, tool));  // a frame is its own ancestor
  EXPECT_FALSE(isAncestor(model, tool, l2));
  EXPECT_FALSE(isAncestor(model, l2, l1));
}

TEST(Model, MissingLinkNamesFileAndJoint) {
  std::string urdf = twoLinkUrdf();
  urdf.replace(urdf.find("<child link=\"l2\"/>"), 18, "<child link=\"l9\"/>");
  const auto message =
      errorOf<ModelError>([&] { buildModelFromText(urdf, "arm.urdf", kTwoLinkConfig, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("arm.urdf"), HasSubstr("l9"), HasSubstr("j2")));
}

TEST(Model, NonNumericLimitNamesFileAndJoint) {
  const auto message = errorOf<ModelError>(
      [&] { buildModelFromText(twoLinkUrdf("abc"), "arm.urdf", kTwoLinkConfig, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("arm.urdf"), HasSubstr("limit"), HasSubstr("[j1]")));
}

TEST(Model, JointLoopIsRejected) {
  std::string urdf = twoLinkUrdf();
  urdf.replace(
      urdf.find("</robot>"), 8,
      R"(<joint name="back" type="fixed"><parent link="tool"/><child link="l1"/></joint></robot>)");
  const auto message =
      errorOf<ModelError>([&] { buildModelFromText(urdf, "loop.urdf", kTwoLinkConfig, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("loop.urdf"), HasSubstr("joint loop"), HasSubstr("'l1'"),
                             HasSubstr("'back'")));
}

// Found by tests/fuzz/fuzz_urdf: TinyXML read past the text after a
// truncated UTF-8 character; a NUL byte hid the rest of the file.
TEST(Model, TextThatIsNotUtf8IsRejected) {
  for (const std::string& bad : {twoLinkUrdf() + "\xee\x02", twoLinkUrdf() + "\xc3",
                                 twoLinkUrdf() + std::string(1, '\0') + "<robot/>"}) {
    const auto message = errorOf<ModelError>(
        [&] { buildModelFromText(bad, "bytes.urdf", kTwoLinkConfig, "c.yaml"); });
    EXPECT_THAT(message, AllOf(HasSubstr("bytes.urdf"), HasSubstr("not UTF-8")));
  }
  EXPECT_NO_THROW(static_cast<void>(buildModelFromText(
      "<!-- d\xc3\xa9j\xc3\xa0 vu -->\n" + twoLinkUrdf(), "utf8.urdf", kTwoLinkConfig, "c.yaml")));
}

TEST(Model, InvertedLimitsAreRejected) {
  const auto message = errorOf<ModelError>(
      [&] { buildModelFromText(twoLinkUrdf("2"), "arm.urdf", kTwoLinkConfig, "c.yaml"); });
  EXPECT_THAT(message,
              AllOf(HasSubstr("arm.urdf"), HasSubstr("joint 'j1' <limit>"), HasSubstr("lower")));
}

TEST(Model, UnknownFrameNamesTheConfigLineAndKey) {
  std::string config = kTwoLinkConfig;
  config.replace(config.find("tool_frame: tool"), 16, "tool_frame: tol");
  const auto message =
      errorOf<ConfigError>([&] { buildModelFromText(twoLinkUrdf(), "r.urdf", config, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("c.yaml:6:17"), HasSubstr("arms[0].tool_frame"),
                             HasSubstr("unknown frame 'tol'")));
}

TEST(Model, UnknownConfigKeyIsRejected) {
  const auto message = errorOf<ConfigError>([&] {
    buildModelFromText(twoLinkUrdf(), "r.urdf", kTwoLinkConfig + "extra: 1\n", "c.yaml");
  });
  EXPECT_THAT(message, AllOf(HasSubstr("c.yaml:11:1"), HasSubstr("unknown key 'extra'")));
}

TEST(Model, UnassignedMovableJointIsRejected) {
  std::string config = kTwoLinkConfig;
  config.replace(config.find("auxiliary_joints: [p]\n"), 22, "");
  const auto message =
      errorOf<ModelError>([&] { buildModelFromText(twoLinkUrdf(), "r.urdf", config, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("r.urdf"), HasSubstr("joint 'p'"), HasSubstr("no arm")));
}

TEST(Model, ArmJointsOutOfChainOrderAreRejected) {
  std::string config = kTwoLinkConfig;
  config.replace(config.find("[j1, j2]"), 8, "[j2, j1]");
  const auto message =
      errorOf<ConfigError>([&] { buildModelFromText(twoLinkUrdf(), "r.urdf", config, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("c.yaml:7"), HasSubstr("joint 'j1'"), HasSubstr("chain")));
}

TEST(Model, UnknownVehicleDofIsRejected) {
  std::string config = kTwoLinkConfig;
  config.replace(config.find("[surge, yaw]"), 12, "[surge, yawn]");
  const auto message =
      errorOf<ConfigError>([&] { buildModelFromText(twoLinkUrdf(), "r.urdf", config, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("c.yaml:2"), HasSubstr("unknown vehicle DOF 'yawn'")));
}

TEST(Model, BaseFrameMustBeTheRoot) {
  std::string config = kTwoLinkConfig;
  config.replace(config.find("base_frame: base\n"), 17, "base_frame: l1\n");
  const auto message =
      errorOf<ConfigError>([&] { buildModelFromText(twoLinkUrdf(), "r.urdf", config, "c.yaml"); });
  EXPECT_THAT(message, AllOf(HasSubstr("c.yaml:1"), HasSubstr("not the root link")));
}

TEST(Model, MissingUrdfFileIsNamed) {
  EXPECT_THAT(errorOf<ModelError>([] { buildModel("/nonexistent.urdf", kConfig); }),
              HasSubstr("/nonexistent.urdf: cannot open"));
}

}  // namespace
}  // namespace uvms
