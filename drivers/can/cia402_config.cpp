#include "drivers/can/cia402_config.hpp"

#include <set>

#include "drivers/common/config_int.hpp"

namespace uvms::drivers {

Cia402Config parseCia402Config(const ConfigNode& node, const Model& model,
                               const std::string& device_name) {
  node.expectOnly({"bus", "mode", "heartbeat_period", "heartbeat_timeout", "feedback_period",
                   "feedback_timeout", "sdo_timeout", "start_timeout", "acceleration",
                   "profile_velocity", "joints"});
  Cia402Config config;
  config.device_name = device_name;
  const auto mode = node.get<std::string>("mode");
  if (mode != "velocity" && mode != "position") {
    node["mode"].fail("expected 'velocity' or 'position', got '" + mode + "'");
  }
  config.position_mode = mode == "position";
  config.heartbeat_period = node.getInRange("heartbeat_period", 0.01, 10.0, 0.1);
  config.heartbeat_timeout = node.getInRange("heartbeat_timeout", 0.02, 30.0, 0.35);
  if (config.heartbeat_timeout <= config.heartbeat_period) {
    node["heartbeat_timeout"].fail("must exceed heartbeat_period");
  }
  config.feedback_period = node.getInRange("feedback_period", 0.001, 1.0, 0.01);
  config.feedback_timeout = node.getInRange("feedback_timeout", 0.005, 10.0, 0.1);
  if (config.feedback_timeout <= config.feedback_period) {
    node["feedback_timeout"].fail("must exceed feedback_period");
  }
  config.sdo_timeout = node.getInRange("sdo_timeout", 0.005, 5.0, 0.1);
  config.start_timeout = node.getInRange("start_timeout", 0.1, 120.0, 5.0);
  config.acceleration = node.getInRange("acceleration", 1e-6, 1e3);
  if (config.position_mode) {
    config.profile_velocity = node.getInRange("profile_velocity", 1e-6, 1e3);
  } else if (node.has("profile_velocity")) {
    node["profile_velocity"].fail("only for mode: position");
  }
  std::set<int> ids;
  for (const ConfigNode& entry : node["joints"].elements()) {
    entry.expectOnly(
        {"name", "node_id", "counts_per_unit", "velocity_counts_per_unit", "direction", "offset"});
    Cia402JointConfig joint;
    joint.name = entry.get<std::string>("name");
    const int index = model.findJoint(joint.name);
    if (index < 0) {
      entry["name"].fail("no joint '" + joint.name + "' in the model");
    }
    const Joint& model_joint = model.joints[static_cast<std::size_t>(index)];
    if (model_joint.type == JointType::kFixed) {
      entry["name"].fail("joint '" + joint.name + "' is fixed");
    }
    const int id = intInRange(entry, "node_id", 1, 127);
    if (!ids.insert(id).second) {
      entry["node_id"].fail("node_id " + std::to_string(id) + " used twice");
    }
    joint.node_id = static_cast<std::uint8_t>(id);
    joint.counts_per_unit = entry.getInRange("counts_per_unit", 1e-6, 1e12);
    joint.velocity_counts_per_unit =
        entry.getInRange("velocity_counts_per_unit", 1e-6, 1e12, joint.counts_per_unit);
    joint.direction = entry.get<double>("direction", 1.0);
    if (joint.direction != 1.0 && joint.direction != -1.0) {
      entry["direction"].fail("expected 1 or -1");
    }
    joint.offset = entry.getInRange("offset", -1e3, 1e3, 0.0);
    joint.lower = model_joint.lower;
    joint.upper = model_joint.upper;
    joint.velocity_limit = model_joint.velocity_limit;
    config.joints.push_back(joint);
  }
  if (config.joints.empty()) {
    node["joints"].fail("at least one joint is required");
  }
  return config;
}

}  // namespace uvms::drivers
