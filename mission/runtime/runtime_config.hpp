#pragma once

// The vehicle's top-level configuration (apps/config/girona1000.yaml): which
// file configures each part, and the loop rates. The parts' YAML files are
// parsed here, with the run's `--set` overrides applied, and handed over as
// documents so that every loader validates the values actually used.

#include <string>
#include <vector>

#include "libuvms/config/config_node.hpp"
#include "libuvms/config/config_overrides.hpp"

namespace uvms::mission {

/// Which task of the hierarchy, controller and joint plays which part in the
/// runtime, by name (the `roles` section of the vehicle YAML). The runtime
/// resolves each name once, at construction: a name the hierarchy, the
/// controllers or the model lack is a ConfigError at the node that gave it.
struct RuntimeRoles {
  ConfigNode vehicle_position{YAML::Node(), ""};      ///< held at start (position task)
  ConfigNode vehicle_heading{YAML::Node(), ""};       ///< held at start (heading task)
  ConfigNode vehicle_velocity{YAML::Node(), ""};      ///< takes the body-twist feed-forward
  ConfigNode probe_pose{YAML::Node(), ""};            ///< holds the probe between touches
  ConfigNode probe_compliant_pose{YAML::Node(), ""};  ///< driven by the admittance
  /// Per arm (a Model arm name): its zeta-fed velocity controller and its
  /// trajectory controller.
  struct ArmControllers {
    std::string arm;
    ConfigNode velocity{YAML::Node(), ""};
    ConfigNode trajectory{YAML::Node(), ""};
  };
  std::vector<ArmControllers> arms;
  ConfigNode piston_joint{YAML::Node(), ""};       ///< the magnet piston (auxiliary joint)
  ConfigNode piston_controller{YAML::Node(), ""};  ///< its position controller
  /// Controllers started with the runtime (velocity controllers and the piston's).
  std::vector<ConfigNode> startup_controllers;
};

/// The model's files (paths resolved against the YAML file's folder), the
/// parts' parsed documents, the roles and the rates.
struct RuntimeConfig {
  std::string urdf;
  std::string model;
  ConfigNode task_priority{YAML::Node(), ""};
  ConfigNode controllers{YAML::Node(), ""};
  ConfigNode trajectories{YAML::Node(), ""};
  ConfigNode force{YAML::Node(), ""};
  ConfigNode thrusters{YAML::Node(), ""};
  ConfigNode vehicle_controller{YAML::Node(), ""};
  /// Structure localization (localizer_config.hpp): the camera calibration
  /// and the localization settings.
  ConfigNode camera{YAML::Node(), ""};
  ConfigNode localization{YAML::Node(), ""};
  /// The navigation filter, its device and its sensors (navigation.yaml:
  /// `filter`, `device`, `sensors`).
  ConfigNode navigation{YAML::Node(), ""};
  double control_rate = 100.0;  ///< [Hz]
  double tree_rate = 10.0;      ///< [Hz] must divide control_rate
  /// [s] the pre-start gate waits this long for every device to be ready.
  double startup_timeout = 30.0;
  /// Cut-off of the low-pass on the surge-velocity derivative used by the
  /// docking contact detector [Hz] (Fig. 16 filters out DVL/nav noise).
  double contact_filter_cutoff = 2.0;
  /// Probe-tip setpoint depth behind the surface during a touch [m]: the
  /// admittance needs a target inside the surface so that contact happens.
  double touch_depth = 0.05;
  RuntimeRoles roles;
};

/// The `--set` scopes of the files the runtime reads (the keys of `files`
/// other than the model's): `force.feedforward.compensation_factor=0` sets a
/// value of the file that `files.force` names.
const std::vector<std::string>& runtimeConfigScopes();

/// Reads the vehicle YAML's `files`, `rates`, `roles`, `contact_filter_cutoff` and
/// `touch_depth` and loads the files with `overrides` applied (each file's
/// scope is its key under `files`); throws ConfigError.
RuntimeConfig loadRuntimeConfig(const ConfigNode& root, const ConfigOverrides& overrides = {});

}  // namespace uvms::mission
