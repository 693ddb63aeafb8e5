#pragma once

// The robot on the command line: `--urdf FILE` and the model YAML option
// (uvms_kin, uvms_tp, uvms_hw), and the `--pose X Y Z QW QX QY QZ --q Q1..QN
// [--piston P]` arguments of the apps that evaluate it at one configuration
// (uvms_kin, uvms_tp).

#include <Eigen/Geometry>

#include "apps/common/cli.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::apps {

/// A vehicle pose in NED and the joint vector in Model q order.
struct Configuration {
  Eigen::Isometry3d vehicle_pose = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
};

/// The model from `--urdf` and `model_option` ("--config" or "--model"),
/// each defaulting to the Girona1000's file in the configuration folder.
Model loadModel(const CommandLine& cli, const std::string& model_option);

/// Reads --pose (unit quaternion, body to NED), --q (the arm joints in zeta
/// order) and --piston (auxiliary joints, default 0); UsageError otherwise.
Configuration parseConfiguration(const CommandLine& cli, const Model& model);

}  // namespace uvms::apps
