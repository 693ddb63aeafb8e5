#pragma once

// `uvms_hw camera`: the camera checked with the driver the mission will
// use, before a mission (docs/deployment.md, "Camera bring-up"): frames
// grabbed on the steady clock, their rate and the driver's counters, and
// the tags the project's detector finds in them.

#include <iosfwd>

#include "libuvms/config/config_node.hpp"

namespace uvms::apps {

/// Opens the camera the set-up names (the hardware YAML's `camera`, else
/// CAMERA.yaml's `source`), grabs `frames` frames, detects the tags of
/// CAMERA.yaml in each and prints JSON: the image size, the driver's
/// counters, the mean period between frames [s], every tag id seen with
/// the number of frames it was in, and the failure that ended the grabs,
/// if any. Returns 0 when all `frames` frames arrived, 1 otherwise.
int checkCamera(const ConfigNode& hardware, const ConfigNode& camera, int frames,
                std::ostream& out);

}  // namespace uvms::apps
