#pragma once

// The Girona1000 model of apps/config, built once per fuzzer process: the
// drivers whose configuration names joints (Bravo, CiA 402) need it, and the
// model is not what those targets fuzz.

#include <string>

#include "libuvms/model/model.hpp"

namespace uvms::fuzz {

inline const Model& girona1000() {
  static const Model model =
      buildModel(std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000.urdf",
                 std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_model.yaml");
  return model;
}

}  // namespace uvms::fuzz
