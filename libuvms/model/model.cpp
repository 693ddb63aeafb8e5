#include "libuvms/model/model.hpp"

#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <urdf_parser/urdf_parser.h>

#include "libuvms/config/config_node.hpp"

namespace uvms {
namespace {

// urdfdom reports why it rejects a file only through console_bridge; this
// handler keeps those messages so that our exception can carry them.
class CapturingOutputHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      messages_ += (messages_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

// urdfdom accepts a link that is the child of two joints (a kinematic loop)
// and then builds a cyclic tree; walking it would never end, and its links'
// shared pointers to their children keep each other alive: the cycle is cut
// before the model is dropped (LeakSanitizer, tests/fuzz/fuzz_urdf).
void rejectJointLoops(urdf::ModelInterface& model, const std::string& name) {
  std::map<std::string, std::string> parent_joint_of;
  for (const auto& [joint_name, joint] : model.joints_) {
    const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, joint_name);
    if (!inserted) {
      const std::string message = name + ": joint loop: link '" + joint->child_link_name +
                                  "' is the child of both joint '" + it->second + "' and joint '" +
                                  joint_name + "' (a URDF must be a tree)";
      for (const auto& [link_name, link] : model.links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
      throw ModelError(message);
    }
  }
}

// TinyXML 2.6.2 (under urdfdom) steps over a multi-byte UTF-8 character by
// its lead byte's length: a character cut short at the end of the text makes
// it read past the buffer (AddressSanitizer, tests/fuzz/fuzz_urdf). XML is
// UTF-8 text without NUL bytes: anything else is refused before parsing.
void requireUtf8Text(const std::string& xml, const std::string& name) {
  for (std::size_t i = 0; i < xml.size();) {
    const auto lead = static_cast<unsigned char>(xml[i]);
    const std::size_t length = lead < 0x80           ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xE  ? 3
                               : (lead >> 3) == 0x1E ? 4
                                                     : 0;
    bool valid = lead != 0 && length > 0 && i + length <= xml.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(xml[i + k]) & 0xC0) == 0x80;
    }
    if (!valid) {
      throw ModelError(name + ": invalid URDF: byte " + std::to_string(i) +
                       " is not UTF-8 text (XML)");
    }
    i += length;
  }
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, const std::string& name) {
  requireUtf8Text(xml, name);
  CapturingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    exception_text = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string why = handler.messages();
    if (!exception_text.empty()) {
      why += (why.empty() ? "" : "; ") + exception_text;
    }
    throw ModelError(name + ": invalid URDF: " + (why.empty() ? "unknown parse error" : why));
  }
  rejectJointLoops(*model, name);
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  placement.linear() = rotation.normalized().toRotationMatrix();
  placement.translation() << pose.position.x, pose.position.y, pose.position.z;
  return placement;
}

void checkFinite(double value, const std::string& urdf_name, const std::string& element,
                 const char* what) {
  if (!std::isfinite(value)) {
    throw ModelError(urdf_name + ": " + element + ": " + what + " is not a finite number");
  }
}

class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, std::string urdf_name)
      : urdf_(urdf), urdf_name_(std::move(urdf_name)) {}

  Model build(const ConfigNode& config) {
    config.expectOnly(
        {"base_frame", "controlled_vehicle_dofs", "arms", "auxiliary_joints", "frames"});
    model_.urdf_source = urdf_name_;
    addFramesFrom(config["base_frame"]);
    assignArms(config["arms"]);
    assignAuxiliaryJoints(config);
    requireEveryMovableJointAssigned();
    readControlledDofs(config["controlled_vehicle_dofs"]);
    readFrameRoles(config);
    fillSupportingJoints();
    return std::move(model_);
  }

 private:
  void addFramesFrom(const ConfigNode& base_node) {
    const auto base_name = base_node.as<std::string>();
    const auto root = urdf_.getRoot();
    if (!root) {
      throw ModelError(urdf_name_ + ": URDF has no root link");
    }
    if (root->name != base_name) {
      base_node.fail("base_frame '" + base_name + "' is not the root link of " + urdf_name_ +
                     " (the root is '" + root->name + "')");
    }
    addLink(*root, -1, nullptr);
  }

  void addLink(const urdf::Link& link, int parent, const urdf::Joint* joint) {
    const int index = static_cast<int>(model_.frames.size());
    Frame frame;
    frame.name = link.name;
    frame.parent = parent;
    if (link.inertial) {
      frame.mass = link.inertial->mass;
      checkFinite(frame.mass, urdf_name_, "link '" + link.name + "' <inertial>", "mass");
      frame.center_of_mass << link.inertial->origin.position.x, link.inertial->origin.position.y,
          link.inertial->origin.position.z;
      const auto& in = *link.inertial;
      frame.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Matrix3d rotation = toIsometry(in.origin).linear();
      frame.inertia = rotation * frame.inertia * rotation.transpose();
    }
    if (joint != nullptr) {
      frame.joint = static_cast<int>(model_.joints.size());
      model_.joints.push_back(makeJoint(*joint, parent, index));
    }
    model_.frames.push_back(std::move(frame));
    for (const auto& child_joint : link.child_joints) {
      const auto child = urdf_.getLink(child_joint->child_link_name);
      addLink(*child, index, child_joint.get());
    }
  }

  Joint makeJoint(const urdf::Joint& source, int parent, int child) const {
    const std::string element = "joint '" + source.name + "'";
    Joint joint;
    joint.name = source.name;
    joint.parent_frame = parent;
    joint.child_frame = child;
    joint.placement = toIsometry(source.parent_to_joint_origin_transform);
    const auto& p = source.parent_to_joint_origin_transform.position;
    for (double v : {p.x, p.y, p.z}) {
      checkFinite(v, urdf_name_, element + " <origin>", "xyz");
    }
    switch (source.type) {
      case urdf::Joint::FIXED:
        joint.type = JointType::kFixed;
        return joint;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        joint.type = JointType::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = JointType::kPrismatic;
        break;
      default:
        throw ModelError(urdf_name_ + ": " + element +
                         ": only fixed, revolute, continuous and prismatic joints are supported");
    }
    Eigen::Vector3d axis(source.axis.x, source.axis.y, source.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-9) {
      throw ModelError(urdf_name_ + ": " + element + " <axis>: axis must be a nonzero vector");
    }
    joint.axis = axis.normalized();
    if (source.type == urdf::Joint::CONTINUOUS) {
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    } else {
      if (!source.limits) {
        throw ModelError(urdf_name_ + ": " + element + ": missing <limit>");
      }
      joint.lower = source.limits->lower;
      joint.upper = source.limits->upper;
      checkFinite(joint.lower, urdf_name_, element + " <limit>", "lower");
      checkFinite(joint.upper, urdf_name_, element + " <limit>", "upper");
      if (!(joint.lower < joint.upper)) {
        throw ModelError(urdf_name_ + ": " + element + " <limit>: lower must be below upper");
      }
    }
    if (!source.limits || !(source.limits->velocity > 0.0) ||
        !std::isfinite(source.limits->velocity)) {
      throw ModelError(urdf_name_ + ": " + element +
                       " <limit>: velocity must be a positive finite number");
    }
    joint.velocity_limit = source.limits->velocity;
    joint.effort_limit = source.limits->effort;
    checkFinite(joint.effort_limit, urdf_name_, element + " <limit>", "effort");
    return joint;
  }

  int requireFrame(const ConfigNode& node) const {
    const auto name = node.as<std::string>();
    const int frame = model_.findFrame(name);
    if (frame < 0) {
      node.fail("unknown frame '" + name + "' (no such link in " + urdf_name_ + ")");
    }
    return frame;
  }

  int requireMovableJoint(const ConfigNode& node) const {
    const auto name = node.as<std::string>();
    const int joint = model_.findJoint(name);
    if (joint < 0) {
      node.fail("unknown joint '" + name + "' (no such joint in " + urdf_name_ + ")");
    }
    if (model_.joints[joint].type == JointType::kFixed) {
      node.fail("joint '" + name + "' is fixed; only movable joints can be listed");
    }
    if (model_.joints[joint].q_index >= 0) {
      node.fail("joint '" + name + "' is listed twice");
    }
    return joint;
  }

  void assignArms(const ConfigNode& arms) {
    model_.nv = kVehicleDofs;
    for (const auto& a : arms.elements()) {
      a.expectOnly({"name", "base_frame", "tool_frame", "joints"});
      Arm arm;
      arm.name = a.get<std::string>("name");
      arm.base_frame = requireFrame(a["base_frame"]);
      arm.tool_frame = requireFrame(a["tool_frame"]);
      if (!isAncestor(model_, arm.base_frame, arm.tool_frame)) {
        a["tool_frame"].fail("tool frame is not downstream of base frame '" +
                             model_.frames[arm.base_frame].name + "'");
      }
      arm.first_zeta = model_.nv;
      int previous_child = arm.base_frame;
      for (const auto& j : a["joints"].elements()) {
        const int joint = requireMovableJoint(j);
        Joint& jm = model_.joints[joint];
        if (!isAncestor(model_, previous_child, jm.parent_frame) ||
            !isAncestor(model_, jm.child_frame, arm.tool_frame)) {
          j.fail("joint '" + jm.name +
                 "' is not the next joint on the chain from the base frame to the tool frame");
        }
        previous_child = jm.child_frame;
        jm.zeta_index = model_.nv++;
        jm.q_index = static_cast<int>(model_.q_joints.size());
        model_.q_joints.push_back(joint);
        model_.velocity_names.push_back(jm.name);
        arm.joints.push_back(joint);
      }
      model_.arms.push_back(std::move(arm));
    }
  }

  void assignAuxiliaryJoints(const ConfigNode& config) {
    const auto aux = config.optional("auxiliary_joints");
    if (!aux) {
      return;
    }
    for (const auto& j : aux->elements()) {
      const int joint = requireMovableJoint(j);
      model_.joints[joint].q_index = static_cast<int>(model_.q_joints.size());
      model_.q_joints.push_back(joint);
      model_.auxiliary_joints.push_back(joint);
    }
  }

  void requireEveryMovableJointAssigned() {
    for (const auto& joint : model_.joints) {
      if (joint.type != JointType::kFixed && joint.q_index < 0) {
        throw ModelError(urdf_name_ + ": joint '" + joint.name +
                         "' is movable but belongs to no arm and is not an auxiliary joint");
      }
    }
    model_.nq = static_cast<int>(model_.q_joints.size());
    static const char* kVehicleNames[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    model_.velocity_names.insert(model_.velocity_names.begin(), std::begin(kVehicleNames),
                                 std::end(kVehicleNames));
  }

  void readControlledDofs(const ConfigNode& dofs) {
    static const std::map<std::string, int> kNames = {{"surge", kSurge}, {"sway", kSway},
                                                      {"heave", kHeave}, {"roll", kRoll},
                                                      {"pitch", kPitch}, {"yaw", kYaw}};
    for (const auto& d : dofs.elements()) {
      const auto name = d.as<std::string>();
      const auto it = kNames.find(name);
      if (it == kNames.end()) {
        d.fail("unknown vehicle DOF '" + name + "' (surge, sway, heave, roll, pitch, yaw)");
      }
      model_.controlled_vehicle_dofs[it->second] = true;
    }
  }

  void readFrameRoles(const ConfigNode& config) {
    const auto roles = config.optional("frames");
    if (!roles) {
      return;
    }
    for (const auto& role : roles->keys()) {
      model_.frame_roles.emplace_back(role, requireFrame((*roles)[role]));
    }
  }

  void fillSupportingJoints() {
    for (auto& frame : model_.frames) {
      if (frame.parent >= 0) {
        frame.supporting_joints = model_.frames[frame.parent].supporting_joints;
        if (model_.joints[frame.joint].q_index >= 0) {
          frame.supporting_joints.push_back(frame.joint);
        }
      }
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string urdf_name_;
  Model model_;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ModelError(path + ": cannot open URDF file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

bool isAncestor(const Model& model, int ancestor, int frame) noexcept {
  for (int f = frame; f >= 0; f = model.frames[static_cast<std::size_t>(f)].parent) {
    if (f == ancestor) {
      return true;
    }
  }
  return false;
}

int Model::findFrame(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int Model::findJoint(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int Model::roleFrame(std::string_view role) const {
  for (const auto& [name, frame] : frame_roles) {
    if (name == role) {
      return frame;
    }
  }
  throw std::out_of_range("model has no frame with role '" + std::string(role) + "'");
}

const Arm& Model::arm(std::string_view name) const {
  for (const auto& a : arms) {
    if (a.name == name) {
      return a;
    }
  }
  throw std::out_of_range("model has no arm '" + std::string(name) + "'");
}

Model buildModelFromText(const std::string& urdf_xml, const std::string& urdf_name,
                         const std::string& config_yaml, const std::string& config_name) {
  const auto urdf = parseUrdf(urdf_xml, urdf_name);
  const auto config = ConfigNode::parse(config_yaml, config_name);
  return ModelBuilder(*urdf, urdf_name).build(config);
}

Model buildModel(const std::string& urdf_path, const std::string& config_path) {
  const auto urdf = parseUrdf(readFile(urdf_path), urdf_path);
  const auto config = ConfigNode::loadFile(config_path);
  return ModelBuilder(*urdf, urdf_path).build(config);
}

}  // namespace uvms
