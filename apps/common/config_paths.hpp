#pragma once

// Where apps find their default data: the configuration (girona1000.urdf
// and the YAML files) and the mission's behaviour trees. Each is looked up
// in an environment variable if set, else in the source tree when running
// from a build tree, else in the installed share/uvms.

#include <string>

namespace uvms::apps {

/// $UVMS_CONFIG_DIR, apps/config of the source tree, or share/uvms/config.
std::string defaultConfigDir();
/// defaultConfigDir() + "/" + file_name.
std::string defaultConfigFile(const std::string& file_name);

/// $UVMS_TREE_DIR, mission/trees of the source tree, or share/uvms/trees.
std::string defaultTreeDir();
/// defaultTreeDir() + "/" + file_name.
std::string defaultTreeFile(const std::string& file_name);

}  // namespace uvms::apps
