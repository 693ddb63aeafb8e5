#pragma once

// The world of the structure localizers' tests: the default configuration,
// plant and scenario, with the plant's true body pose as the localizers'
// pose input.

#include <cstdint>

#include <Eigen/Geometry>

#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/scenario.hpp"
#include "drivers/sim/simulator.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"
#include "mission/runtime/localizer_config.hpp"
#include "mission/runtime/runtime_config.hpp"

namespace uvms::mission::testing {

/// The default configuration and scenario's world and localizer settings.
struct LocalizerWorld {
  LocalizerWorld()
      : config(loadRuntimeConfig(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/girona1000.yaml"))),
        model(buildModel(config.urdf, config.model)),
        plant(drivers::sim::loadPlantParameters(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/sim/girona1000_plant.yaml"), model)),
        scenario(drivers::sim::loadScenario(
            ConfigNode::loadFile(UVMS_SOURCE_DIR "/apps/config/sim/default_scenario.yaml"), model,
            plant)),
        localizer(loadLocalizerConfig(config.localization, config.camera)) {}
  RuntimeConfig config;
  Model model;
  drivers::sim::PlantParameters plant;
  drivers::sim::Scenario scenario;
  LocalizerConfig localizer;
};

/// Loaded once per test binary.
inline LocalizerWorld& world() {
  static LocalizerWorld w;
  return w;
}

/// The plant's true body pose (the localizer's input in these tests).
inline Eigen::Isometry3d bodyPose(const drivers::sim::Simulator& sim) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = sim.plant().state().orientation.toRotationMatrix();
  pose.translation() = sim.plant().state().position;
  return pose;
}

/// Steps a simulator by `dt` [s]; true when the camera exposed.
inline bool stepAndExpose(drivers::sim::Simulator& sim, double dt) {
  const std::uint64_t before = sim.camera().exposures();
  sim.step(dt);
  return sim.camera().exposures() != before;
}

}  // namespace uvms::mission::testing
