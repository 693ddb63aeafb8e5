#pragma once

// Everything structure localization is configured with: the camera's
// calibration and tag size (CAMERA.yaml, apps/config/camera.yaml) and the
// localization YAML (apps/config/localization.yaml) — detector, marker map,
// cylinder fit, setpoints, and how long the mission collects images.

#include <string>

#include "drivers/vision/camera_model.hpp"
#include "drivers/vision/tag_detector.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/localization/cylinder_fit.hpp"
#include "libuvms/localization/marker_map.hpp"
#include "libuvms/localization/setpoints.hpp"

namespace uvms::mission {

/// When the mission's localization stops collecting images and fits.
struct CollectionConfig {
  /// [s] images are collected at least this long, so that every marker is
  /// seen from more than one vehicle pose before the fit trusts it.
  double min_duration = 3.0;
  /// The fit runs once this many markers are trusted (3 is the least a
  /// circle of known radius needs to tell a wrong marker).
  int min_trusted_markers = 3;
  /// [s] localization fails when no good fit was possible by then.
  double max_duration = 45.0;
};

/// Camera, detector, marker map, fit, setpoints and collection settings.
struct LocalizerConfig {
  drivers::CameraConfig camera;
  drivers::TagDetectorConfig detector;
  MarkerMapConfig marker_map;
  CylinderFitConfig cylinder;
  SetpointConfig setpoints;
  CollectionConfig collection;
};

/// Reads the `collection` section (every key optional, defaults above).
CollectionConfig loadCollectionConfig(const ConfigNode& node);

/// Reads the localization YAML's root (detector, marker_map, cylinder,
/// setpoints, collection) and the camera's; throws ConfigError naming the
/// file, line and key.
LocalizerConfig loadLocalizerConfig(const ConfigNode& localization, const ConfigNode& camera);

}  // namespace uvms::mission
