#include "drivers/serial/bravo_config.hpp"

#include <set>

#include "drivers/common/config_int.hpp"

namespace uvms::drivers {

BravoConfig parseBravoConfig(const ConfigNode& node, const Model& model) {
  node.expectOnly({"transport", "feedback", "heartbeat_rate", "watchdog_timeout", "start_timeout",
                   "joints", "ft_sensor"});
  BravoConfig config;
  config.transport = parseByteTransportConfig(node["transport"]);
  const auto feedback = node.get<std::string>("feedback", "heartbeat");
  if (feedback != "heartbeat" && feedback != "request") {
    node["feedback"].fail("expected 'heartbeat' or 'request', got '" + feedback + "'");
  }
  config.heartbeat = feedback == "heartbeat";
  config.heartbeat_rate = intInRange(node, "heartbeat_rate", 1, 255, 50);
  config.watchdog_timeout = node.getInRange("watchdog_timeout", 0.005, 10.0);
  config.start_timeout = node.getInRange("start_timeout", 0.1, 60.0, 3.0);

  std::set<int> device_ids;
  for (const ConfigNode& entry : node["joints"].elements()) {
    entry.expectOnly({"name", "device_id", "direction", "offset"});
    BravoJointConfig joint;
    joint.name = entry.get<std::string>("name");
    const int index = model.findJoint(joint.name);
    if (index < 0) {
      entry["name"].fail("no joint '" + joint.name + "' in the model");
    }
    const Joint& model_joint = model.joints[static_cast<std::size_t>(index)];
    if (model_joint.type != JointType::kRevolute) {
      entry["name"].fail("joint '" + joint.name + "' is not revolute");
    }
    const int device_id = intInRange(entry, "device_id", 1, 254);
    if (!device_ids.insert(device_id).second) {
      entry["device_id"].fail("device_id " + std::to_string(device_id) + " used twice");
    }
    joint.device_id = static_cast<std::uint8_t>(device_id);
    joint.direction = entry.get<double>("direction", 1.0);
    if (joint.direction != 1.0 && joint.direction != -1.0) {
      entry["direction"].fail("expected 1 or -1");
    }
    joint.offset = entry.getInRange("offset", -7.0, 7.0, 0.0);
    joint.lower = model_joint.lower;
    joint.upper = model_joint.upper;
    joint.velocity_limit = model_joint.velocity_limit;
    config.joints.push_back(joint);
  }
  if (config.joints.empty()) {
    node["joints"].fail("at least one joint is required");
  }
  const ConfigNode ft = node["ft_sensor"];
  ft.expectOnly({"device_id", "watchdog_timeout"});
  const int ft_id = intInRange(ft, "device_id", 1, 254, 0x0D);
  if (device_ids.count(ft_id) != 0) {
    ft["device_id"].fail("device_id " + std::to_string(ft_id) + " is also a joint");
  }
  config.ft_device_id = static_cast<std::uint8_t>(ft_id);
  config.ft_watchdog_timeout = ft.getInRange("watchdog_timeout", 0.005, 10.0, 0.2);
  return config;
}

}  // namespace uvms::drivers
