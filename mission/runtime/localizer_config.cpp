#include "mission/runtime/localizer_config.hpp"

namespace uvms::mission {

CollectionConfig loadCollectionConfig(const ConfigNode& node) {
  node.expectOnly({"min_duration", "min_trusted_markers", "max_duration"});
  CollectionConfig c;
  c.min_duration = node.getInRange("min_duration", 0.0, 600.0, c.min_duration);
  c.min_trusted_markers = node.get<int>("min_trusted_markers", c.min_trusted_markers);
  if (c.min_trusted_markers < 3) {
    node["min_trusted_markers"].fail("the fit needs at least 3 trusted markers");
  }
  c.max_duration = node.getInRange("max_duration", c.min_duration, 3600.0, c.max_duration);
  return c;
}

LocalizerConfig loadLocalizerConfig(const ConfigNode& localization, const ConfigNode& camera) {
  localization.expectOnly({"detector", "marker_map", "cylinder", "setpoints", "collection"});
  LocalizerConfig config;
  config.camera = drivers::loadCameraConfig(camera);
  config.detector = drivers::loadTagDetectorConfig(localization["detector"]);
  config.marker_map = loadMarkerMapConfig(localization["marker_map"]);
  config.cylinder = loadCylinderFitConfig(localization["cylinder"]);
  config.setpoints = loadSetpointConfig(localization["setpoints"]);
  if (localization.has("collection")) {
    config.collection = loadCollectionConfig(localization["collection"]);
  }
  return config;
}

}  // namespace uvms::mission
