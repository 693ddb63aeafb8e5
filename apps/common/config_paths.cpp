#include "apps/common/config_paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace uvms::apps {
namespace {

std::string lookUp(const char* variable, const char* source_dir, const char* install_dir) {
  if (const char* env = std::getenv(variable); env != nullptr && *env != '\0') {
    return env;
  }
  if (std::filesystem::is_directory(source_dir)) {
    return source_dir;
  }
  return install_dir;
}

}  // namespace

std::string defaultConfigDir() {
  return lookUp("UVMS_CONFIG_DIR", UVMS_SOURCE_CONFIG_DIR, UVMS_INSTALL_CONFIG_DIR);
}

std::string defaultConfigFile(const std::string& file_name) {
  return defaultConfigDir() + "/" + file_name;
}

std::string defaultTreeDir() {
  return lookUp("UVMS_TREE_DIR", UVMS_SOURCE_TREE_DIR, UVMS_INSTALL_TREE_DIR);
}

std::string defaultTreeFile(const std::string& file_name) {
  return defaultTreeDir() + "/" + file_name;
}

}  // namespace uvms::apps
