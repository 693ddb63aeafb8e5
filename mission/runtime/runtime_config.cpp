#include "mission/runtime/runtime_config.hpp"

#include <cmath>

namespace uvms::mission {

const std::vector<std::string>& runtimeConfigScopes() {
  static const std::vector<std::string> scopes{
      "task_priority",      "controllers", "trajectories", "force",     "thrusters",
      "vehicle_controller", "camera",      "localization", "navigation"};
  return scopes;
}

namespace {

RuntimeRoles loadRoles(const ConfigNode& node) {
  node.expectOnly({"tasks", "arms", "piston", "startup_controllers"});
  RuntimeRoles roles;
  const ConfigNode tasks = node["tasks"];
  tasks.expectOnly({"vehicle_position", "vehicle_heading", "vehicle_velocity", "probe_pose",
                    "probe_compliant_pose"});
  roles.vehicle_position = tasks["vehicle_position"];
  roles.vehicle_heading = tasks["vehicle_heading"];
  roles.vehicle_velocity = tasks["vehicle_velocity"];
  roles.probe_pose = tasks["probe_pose"];
  roles.probe_compliant_pose = tasks["probe_compliant_pose"];
  const ConfigNode arms = node["arms"];
  for (const std::string& arm : arms.keys()) {
    const ConfigNode controllers = arms[arm];
    controllers.expectOnly({"velocity_controller", "trajectory_controller"});
    roles.arms.push_back(
        {arm, controllers["velocity_controller"], controllers["trajectory_controller"]});
  }
  const ConfigNode piston = node["piston"];
  piston.expectOnly({"joint", "controller"});
  roles.piston_joint = piston["joint"];
  roles.piston_controller = piston["controller"];
  roles.startup_controllers = node["startup_controllers"].elements();
  return roles;
}

}  // namespace

RuntimeConfig loadRuntimeConfig(const ConfigNode& root, const ConfigOverrides& overrides) {
  root.expectOnly({"files", "rates", "startup_timeout", "roles", "contact_filter_cutoff",
                   "touch_depth", "sim", "telemetry", "mission"});
  RuntimeConfig config;
  const ConfigNode files = root["files"];
  files.expectOnly({"urdf", "model", "task_priority", "controllers", "trajectories", "force",
                    "thrusters", "vehicle_controller", "camera", "localization", "navigation"});
  config.urdf = files["urdf"].asPath();
  config.model = files["model"].asPath();
  const auto load = [&](const std::string& key) {
    return overrides.loadFile(files[key].asPath(), key);
  };
  config.task_priority = load("task_priority");
  config.controllers = load("controllers");
  config.trajectories = load("trajectories");
  config.force = load("force");
  config.thrusters = load("thrusters");
  config.vehicle_controller = load("vehicle_controller");
  config.camera = load("camera");
  config.localization = load("localization");
  config.navigation = load("navigation");
  const ConfigNode rates = root["rates"];
  rates.expectOnly({"control", "tree"});
  config.control_rate = rates.getInRange("control", 10.0, 1000.0);
  config.tree_rate = rates.getInRange("tree", 1.0, config.control_rate);
  const double ratio = config.control_rate / config.tree_rate;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) {
    rates["tree"].fail("the tree rate must divide the control rate");
  }
  config.startup_timeout = root.getInRange("startup_timeout", 0.1, 3600.0);
  config.contact_filter_cutoff = root.getInRange("contact_filter_cutoff", 0.05, 50.0);
  config.touch_depth = root.getInRange("touch_depth", 0.0, 0.3);
  config.roles = loadRoles(root["roles"]);
  return config;
}

}  // namespace uvms::mission
