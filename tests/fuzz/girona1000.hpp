#pragma once

// The Girona1000 of apps/config, read once per fuzzer process: its model
// (the drivers whose configuration names joints need it) and its hardware
// YAML (the Bravo and CiA 402 targets run the vehicle's own driver
// configuration). Neither is what those targets fuzz.

#include <string>

#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"

namespace uvms::fuzz {

inline const Model& girona1000() {
  static const Model model =
      buildModel(std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000.urdf",
                 std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_model.yaml");
  return model;
}

/// apps/config/girona1000_hw.yaml.
inline const ConfigNode& girona1000Hardware() {
  static const ConfigNode root =
      ConfigNode::loadFile(std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_hw.yaml");
  return root;
}

}  // namespace uvms::fuzz
