#include "libuvms/navigation/navigation_filter_config.hpp"

#include <vector>

namespace uvms::navigation {

const char* aidingName(Aiding aiding) noexcept {
  switch (aiding) {
    case Aiding::kAttitude:
      return "attitude";
    case Aiding::kHeading:
      return "heading";
    case Aiding::kDvl:
      return "dvl";
    case Aiding::kDepth:
      return "depth";
    case Aiding::kPosition:
      return "position";
    case Aiding::kCount:
      break;
  }
  return "?";
}

namespace {

// The keys every aiding map has, plus its own noise keys.
AidingConfig parseAiding(const ConfigNode& node, std::vector<std::string> noise_keys) {
  noise_keys.insert(noise_keys.end(), {"mount", "timeout", "gate"});
  node.expectOnly(noise_keys);
  AidingConfig config;
  config.mount = parseSensorMount(node["mount"]);
  config.timeout = node.getInRange("timeout", 1e-3, 3600.0);
  // Below 1 a gate rejects most good samples even in one dimension.
  config.gate = node.getInRange("gate", 1.0, 1e6);
  return config;
}

}  // namespace

NavigationFilterConfig NavigationFilterConfig::fromConfig(const ConfigNode& node) {
  node.expectOnly({"gravity", "history", "imu_period", "max_imu_gap", "imu", "initial_stddev",
                   "attitude", "heading", "dvl", "depth", "position", "max_position_stddev"});
  NavigationFilterConfig c;
  c.gravity = node.getInRange("gravity", 9.7, 9.9);
  c.imu_period = node.getInRange("imu_period", 1e-4, 0.1);
  c.history = node.getInRange("history", 0.0, 5.0);
  c.max_imu_gap = node.getInRange("max_imu_gap", c.imu_period, 1.0);

  const ConfigNode imu = node["imu"];
  imu.expectOnly(
      {"mount", "gyro_noise", "accel_noise", "gyro_bias_walk", "accel_bias_walk", "velocity_walk"});
  c.imu_mount = parseSensorMount(imu["mount"]);
  c.gyro_noise = imu.getInRange("gyro_noise", 1e-9, 1.0);
  c.accel_noise = imu.getInRange("accel_noise", 1e-9, 10.0);
  c.gyro_bias_walk = imu.getInRange("gyro_bias_walk", 0.0, 1.0);
  c.accel_bias_walk = imu.getInRange("accel_bias_walk", 0.0, 1.0);
  c.velocity_walk = imu.getInRange("velocity_walk", 0.0, 10.0);

  const ConfigNode initial = node["initial_stddev"];
  initial.expectOnly({"position", "depth", "velocity", "attitude", "gyro_bias", "accel_bias"});
  c.initial_position_stddev = initial.getInRange("position", 1e-6, 1e5);
  c.initial_depth_stddev = initial.getInRange("depth", 1e-6, 1e5);
  c.initial_velocity_stddev = initial.getInRange("velocity", 1e-6, 100.0);
  c.initial_attitude_stddev = initial.getInRange("attitude", 1e-6, 3.2);
  c.initial_gyro_bias_stddev = initial.getInRange("gyro_bias", 1e-9, 1.0);
  c.initial_accel_bias_stddev = initial.getInRange("accel_bias", 1e-9, 10.0);

  c.attitude = parseAiding(node["attitude"], {"roll_pitch_stddev", "heading_stddev"});
  c.roll_pitch_stddev = node["attitude"].getInRange("roll_pitch_stddev", 1e-6, 1.0);
  c.attitude_heading_stddev = node["attitude"].getInRange("heading_stddev", 1e-6, 1.0);
  c.heading = parseAiding(node["heading"], {"stddev"});
  c.heading_stddev = node["heading"].getInRange("stddev", 1e-6, 1.0);
  c.dvl = parseAiding(node["dvl"], {"velocity_stddev"});
  c.dvl_velocity_stddev = node["dvl"].getInRange("velocity_stddev", 1e-6, 1.0);
  c.depth = parseAiding(node["depth"], {"stddev"});
  c.depth_stddev = node["depth"].getInRange("stddev", 1e-6, 10.0);
  c.position = parseAiding(node["position"], {});
  c.max_position_stddev = node.getInRange("max_position_stddev", 1e-3, 1e5);
  return c;
}

NavigationFilterConfig NavigationFilterConfig::loadFile(const std::string& path) {
  return fromConfig(ConfigNode::loadFile(path)["filter"]);
}

}  // namespace uvms::navigation
