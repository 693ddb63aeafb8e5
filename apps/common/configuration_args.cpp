#include "apps/common/configuration_args.hpp"

#include <cmath>
#include <string>

#include "apps/common/config_paths.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"

namespace uvms::apps {

Model loadModel(const CommandLine& cli, const std::string& model_option) {
  return buildModel(cli.value("--urdf", defaultConfigFile("girona1000.urdf")),
                    cli.value(model_option, defaultConfigFile("girona1000_model.yaml")));
}

Configuration parseConfiguration(const CommandLine& cli, const Model& model) {
  if (!cli.has("--pose")) {
    throw UsageError("--pose X Y Z QW QX QY QZ is required");
  }
  const auto pose = cli.numbers("--pose");
  const Eigen::Quaterniond orientation(pose[3], pose[4], pose[5], pose[6]);
  if (std::abs(orientation.norm() - 1.0) > 1e-3) {
    throw UsageError("--pose quaternion is not unit (norm " + std::to_string(orientation.norm()) +
                     ")");
  }
  const auto arm_q = cli.numbers("--q");
  const auto aux_q = cli.numbers("--piston");
  const int n_arm = model.nv - kVehicleDofs;
  const int n_aux = model.nq - n_arm;
  if (static_cast<int>(arm_q.size()) != n_arm) {
    throw UsageError("--q takes " + std::to_string(n_arm) + " joint values, got " +
                     std::to_string(arm_q.size()));
  }
  if (cli.has("--piston") && static_cast<int>(aux_q.size()) != n_aux) {
    throw UsageError("--piston takes " + std::to_string(n_aux) + " value(s), got " +
                     std::to_string(aux_q.size()));
  }
  Configuration configuration;
  configuration.vehicle_pose = vehiclePose({pose[0], pose[1], pose[2]}, orientation);
  configuration.q = Eigen::VectorXd::Zero(model.nq);
  for (int i = 0; i < n_arm; ++i) {
    configuration.q[i] = arm_q[static_cast<std::size_t>(i)];
  }
  for (std::size_t i = 0; i < aux_q.size(); ++i) {
    configuration.q[n_arm + static_cast<int>(i)] = aux_q[i];
  }
  return configuration;
}

}  // namespace uvms::apps
