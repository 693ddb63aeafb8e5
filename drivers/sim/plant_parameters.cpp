#include "drivers/sim/plant_parameters.hpp"

#include <filesystem>
#include <stdexcept>

#include "libuvms/config/config_node.hpp"

namespace uvms::drivers::sim {
namespace {

Vector6d readVector6(const ConfigNode& node, const std::string& key, double lo, double hi) {
  const auto values = node.getNumbers(key, 6);
  Vector6d out;
  for (int i = 0; i < 6; ++i) {
    if (values[static_cast<std::size_t>(i)] < lo || values[static_cast<std::size_t>(i)] > hi) {
      node[key].fail("entry " + std::to_string(i) + " out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
    }
    out[i] = values[static_cast<std::size_t>(i)];
  }
  return out;
}

// One true/calibrated force ratio per thruster.
Eigen::VectorXd readGains(const ConfigNode& node, const std::string& key, int n) {
  const auto values = node.getNumbers(key, n);
  Eigen::VectorXd gains(n);
  for (int i = 0; i < n; ++i) {
    gains[i] = values[static_cast<std::size_t>(i)];
    if (!(gains[i] > 0.0 && gains[i] <= 2.0)) {
      node[key].fail("entry " + std::to_string(i) + " must be in (0, 2]");
    }
  }
  return gains;
}

DeviceTiming readTiming(const ConfigNode& node) {
  DeviceTiming timing;
  timing.rate = node.getInRange("feedback_rate", 0.1, 10000.0);
  timing.timeout = node.getInRange("timeout", 1e-3, 60.0);
  if (timing.timeout <= 1.0 / timing.rate) {
    node["timeout"].fail("must exceed the feedback period (" + std::to_string(1.0 / timing.rate) +
                         " s), or the watchdog trips between samples");
  }
  return timing;
}

ServoGroupParameters readServoGroup(const ConfigNode& node) {
  node.expectOnly({"time_constant", "feedback_rate", "timeout"});
  ServoGroupParameters group;
  group.time_constant = node.getInRange("time_constant", 1e-3, 10.0);
  group.timing = readTiming(node);
  return group;
}

SensorTiming readSensorTiming(const ConfigNode& node) {
  return {node.getInRange("rate", 0.01, 10000.0), node.getInRange("latency", 0.0, 5.0)};
}

NavigationSensorParameters readNavigationSensors(const ConfigNode& node) {
  node.expectOnly({"ins", "dvl", "pressure", "gps"});
  NavigationSensorParameters p;
  const ConfigNode ins = node["ins"];
  ins.expectOnly({"mount", "rate", "latency"});
  p.imu_mount = navigation::parseSensorMount(ins["mount"]);
  p.imu = readSensorTiming(ins);
  const ConfigNode dvl = node["dvl"];
  dvl.expectOnly({"mount", "rate", "latency", "altitude_min", "altitude_max"});
  p.dvl_mount = navigation::parseSensorMount(dvl["mount"]);
  p.dvl = readSensorTiming(dvl);
  p.dvl_altitude_min = dvl.getInRange("altitude_min", 0.0, 1e3);
  p.dvl_altitude_max = dvl.getInRange("altitude_max", 0.0, 1e4);
  if (p.dvl_altitude_max <= p.dvl_altitude_min) {
    dvl["altitude_max"].fail("must exceed altitude_min");
  }
  const ConfigNode pressure = node["pressure"];
  pressure.expectOnly({"mount", "rate", "latency"});
  p.pressure_mount = navigation::parseSensorMount(pressure["mount"]);
  p.pressure = readSensorTiming(pressure);
  const ConfigNode gps = node["gps"];
  gps.expectOnly({"mount", "rate", "latency", "max_antenna_depth"});
  p.gps_mount = navigation::parseSensorMount(gps["mount"]);
  p.gps = readSensorTiming(gps);
  p.gps_max_antenna_depth = gps.getInRange("max_antenna_depth", -10.0, 10.0);
  return p;
}

CameraError readCameraError(const ConfigNode& node) {
  node.expectOnly({"focal_scale", "principal_point", "distortion", "position", "rpy"});
  CameraError error;
  error.focal_scale = node.getInRange("focal_scale", 0.5, 2.0);
  const auto principal_point = node.getNumbers("principal_point", 2);
  error.principal_point << principal_point[0], principal_point[1];
  error.distortion = node.getNumbers("distortion");
  if (error.distortion.size() > 14) {
    node["distortion"].fail("OpenCV takes at most 14 distortion coefficients");
  }
  const auto position = node.getNumbers("position", 3);
  error.position << position[0], position[1], position[2];
  const auto rpy = node.getNumbers("rpy", 3);
  error.rpy << rpy[0], rpy[1], rpy[2];
  // A camera more than 10 cm or 10 degrees from its calibration is not
  // calibrated: most likely a unit mistake in the file.
  if (error.position.norm() > 0.1) {
    node["position"].fail("more than 0.1 m from the calibration");
  }
  if (error.rpy.norm() > 0.175) {
    node["rpy"].fail("more than 0.175 rad from the calibration");
  }
  return error;
}

// A file named in `node` (a path relative to the file being read), which
// must exist: a wrong path is reported where it is written.
std::string referencedFile(const ConfigNode& node) {
  const std::string path = node.asPath();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    node.fail("cannot open '" + path + "'");
  }
  return path;
}

}  // namespace

PlantParameters loadPlantParameters(const std::string& path, const Model& model) {
  return loadPlantParameters(ConfigNode::loadFile(path), model);
}

PlantParameters loadPlantParameters(const ConfigNode& root, const Model& model) {
  root.expectOnly({"integration", "vehicle", "thrusters", "arms", "probe_contact", "magnet",
                   "collision", "ft_sensor", "navigation_sensors", "camera"});
  PlantParameters plant;

  const ConfigNode integration = root["integration"];
  integration.expectOnly({"step"});
  plant.physics_step = integration.getInRange("step", 1e-5, 0.01);

  const ConfigNode vehicle = root["vehicle"];
  vehicle.expectOnly({"trim_configuration", "mass_scale", "net_buoyancy", "metacentric_height",
                      "link_wet_weight_fraction", "hull_height", "added_mass", "linear_damping",
                      "quadratic_damping"});
  plant.buoyancy.trim_configuration = loadJointPositions(vehicle["trim_configuration"], model);
  plant.buoyancy.mass_scale = vehicle.getInRange("mass_scale", 0.5, 2.0);
  plant.buoyancy.net_buoyancy = vehicle.getInRange("net_buoyancy", -1e4, 1e4);
  plant.buoyancy.metacentric_height = vehicle.getInRange("metacentric_height", 0.0, 5.0);
  plant.buoyancy.link_wet_weight_fraction =
      vehicle.getInRange("link_wet_weight_fraction", 0.0, 1.0);
  plant.buoyancy.hull_height = vehicle.getInRange("hull_height", 0.05, 5.0);
  plant.added_mass = readVector6(vehicle, "added_mass", 0.0, 1e5);
  plant.linear_damping = readVector6(vehicle, "linear_damping", 0.0, 1e6);
  plant.quadratic_damping = readVector6(vehicle, "quadratic_damping", 0.0, 1e6);

  const ConfigNode thrusters = root["thrusters"];
  thrusters.expectOnly({"layout", "gain", "reverse_gain", "dead_band_scale", "time_constant",
                        "max_rpm", "feedback_rate", "timeout"});
  plant.thrusters = loadThrusterLayout(referencedFile(thrusters["layout"]));
  const auto n = static_cast<int>(plant.thrusters.thrusters.size());
  plant.thruster_mismatch.forward_gain = readGains(thrusters, "gain", n);
  plant.thruster_mismatch.reverse_gain = readGains(thrusters, "reverse_gain", n);
  plant.thruster_mismatch.dead_band_scale = thrusters.getInRange("dead_band_scale", 0.0, 5.0);
  plant.thruster_time_constant = thrusters.getInRange("time_constant", 1e-3, 10.0);
  plant.thruster_max_rpm = thrusters.getInRange("max_rpm", 1.0, 1e5);
  plant.thruster_timing = readTiming(thrusters);

  const ConfigNode arms = root["arms"];
  arms.expectOnly({"eca", "bravo", "piston"});
  plant.eca = readServoGroup(arms["eca"]);
  plant.bravo = readServoGroup(arms["bravo"]);
  plant.piston = readServoGroup(arms["piston"]);

  plant.probe_contact = loadContactParameters(root["probe_contact"]);

  const ConfigNode magnet = root["magnet"];
  magnet.expectOnly({"attach_extension", "attach_angle", "release_travel", "reattach_gap",
                     "normal_stiffness", "tangential_stiffness", "rotational_stiffness",
                     "linear_damping", "angular_damping", "friction"});
  MagnetParameters& m = plant.magnet;
  const int piston_joint = model.findJoint("eca_piston");
  if (piston_joint < 0) {
    magnet.fail("the model has no joint 'eca_piston' for the magnet");
  }
  const Joint& piston = model.joints[static_cast<std::size_t>(piston_joint)];
  m.attach_extension = magnet.getInRange("attach_extension", piston.lower, piston.upper);
  m.attach_angle = magnet.getInRange("attach_angle", 0.0, 1.5);
  m.release_travel = magnet.getInRange("release_travel", 0.0, piston.upper - piston.lower);
  m.reattach_gap = magnet.getInRange("reattach_gap", 0.0, 1.0);
  m.normal_stiffness = magnet.getInRange("normal_stiffness", 1.0, 1e8);
  m.tangential_stiffness = magnet.getInRange("tangential_stiffness", 1.0, 1e8);
  m.rotational_stiffness = magnet.getInRange("rotational_stiffness", 1e-3, 1e7);
  m.linear_damping = magnet.getInRange("linear_damping", 0.0, 1e6);
  m.angular_damping = magnet.getInRange("angular_damping", 0.0, 1e5);
  m.friction = magnet.getInRange("friction", 0.0, 2.0);

  plant.collision = loadCollisionGeometry(root["collision"], model);

  const ConfigNode ft = root["ft_sensor"];
  ft.expectOnly({"feedback_rate", "timeout", "range", "scale"});
  plant.ft_timing = readTiming(ft);
  plant.ft_range = readVector6(ft, "range", 1e-3, 1e6);
  plant.ft_scale = ft.getInRange("scale", 0.5, 2.0);

  plant.navigation_sensors = readNavigationSensors(root["navigation_sensors"]);

  const ConfigNode camera = root["camera"];
  camera.expectOnly({"config", "rate", "frame_timeout", "error"});
  plant.camera = trueCamera(loadCameraConfig(referencedFile(camera["config"])).model,
                            readCameraError(camera["error"]));
  plant.camera_rate = camera.getInRange("rate", 0.1, 1000.0);
  // Below two frame periods, one late frame would fault the camera.
  plant.camera_frame_timeout = camera.getInRange("frame_timeout", 2.0 / plant.camera_rate, 60.0);

  // The dynamics must be well posed with these numbers: report it where
  // the offending figures are written.
  try {
    VehicleDynamics check(vehicleDynamicsParameters(model, plant));
  } catch (const std::invalid_argument& e) {
    vehicle["added_mass"].fail(e.what());
  }
  try {
    (void)computeHydrostatics(model, plant.buoyancy);
  } catch (const std::invalid_argument& e) {
    vehicle["net_buoyancy"].fail(e.what());
  }
  return plant;
}

VehicleDynamicsParameters vehicleDynamicsParameters(const Model& model,
                                                    const PlantParameters& plant) {
  VehicleDynamicsParameters p;
  p.rigid_body_mass =
      plant.buoyancy.mass_scale * compositeRigidBodyMass(model, plant.buoyancy.trim_configuration);
  p.added_mass = plant.added_mass.asDiagonal();
  p.linear_damping = plant.linear_damping;
  p.quadratic_damping = plant.quadratic_damping;
  return p;
}

Eigen::VectorXd loadJointPositions(const ConfigNode& node, const Model& model) {
  std::vector<std::string> names;
  for (int j : model.q_joints) {
    names.push_back(model.joints[static_cast<std::size_t>(j)].name);
  }
  node.expectOnly(names);
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    const Joint& joint = model.joints[static_cast<std::size_t>(model.q_joints[i])];
    q[i] = node.getInRange(joint.name, joint.lower, joint.upper);
  }
  return q;
}

}  // namespace uvms::drivers::sim
