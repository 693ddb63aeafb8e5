#include "drivers/common/device_joint_config.hpp"

#include <set>

#include "drivers/common/config_int.hpp"

namespace uvms::drivers {

std::vector<DeviceJointConfig> readDeviceJoints(const ConfigNode& section, const Model& model,
                                                const DeviceJointRules& rules) {
  std::vector<std::string> keys = {"name", rules.id_key, "direction", "offset"};
  keys.insert(keys.end(), rules.driver_keys.begin(), rules.driver_keys.end());
  std::vector<DeviceJointConfig> joints;
  std::set<std::string> names;
  std::set<int> ids;
  for (const ConfigNode& entry : section["joints"].elements()) {
    entry.expectOnly(keys);
    DeviceJointConfig joint;
    joint.name = entry.get<std::string>("name");
    const int index = model.findJoint(joint.name);
    if (index < 0) {
      entry["name"].fail("no joint '" + joint.name + "' in the model");
    }
    if (!names.insert(joint.name).second) {
      entry["name"].fail("joint '" + joint.name + "' listed twice");
    }
    const Joint& model_joint = model.joints[static_cast<std::size_t>(index)];
    if (rules.revolute_only && model_joint.type != JointType::kRevolute) {
      entry["name"].fail("joint '" + joint.name + "' is not revolute");
    }
    if (model_joint.type == JointType::kFixed) {
      entry["name"].fail("joint '" + joint.name + "' is fixed");
    }
    const int id = intInRange(entry, rules.id_key, rules.id_min, rules.id_max);
    if (!ids.insert(id).second) {
      entry[rules.id_key].fail(rules.id_key + " " + std::to_string(id) + " used twice");
    }
    joint.id = static_cast<std::uint8_t>(id);
    joint.direction = entry.get<double>("direction", 1.0);
    if (joint.direction != 1.0 && joint.direction != -1.0) {
      entry["direction"].fail("expected 1 or -1");
    }
    joint.offset = entry.getInRange("offset", -rules.max_offset, rules.max_offset, 0.0);
    joint.lower = model_joint.lower;
    joint.upper = model_joint.upper;
    joint.velocity_limit = model_joint.velocity_limit;
    joints.push_back(joint);
  }
  if (joints.empty()) {
    section["joints"].fail("at least one joint is required");
  }
  return joints;
}

}  // namespace uvms::drivers
