#include "drivers/common/config_int.hpp"

namespace uvms::drivers {

int intInRange(const ConfigNode& node, const std::string& key, int lo, int hi) {
  const ConfigNode child = node[key];
  const int value = child.as<int>();
  if (value < lo || value > hi) {
    child.fail("value " + std::to_string(value) + " out of range [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
  }
  return value;
}

int intInRange(const ConfigNode& node, const std::string& key, int lo, int hi, int default_value) {
  return node.has(key) ? intInRange(node, key, lo, hi) : default_value;
}

}  // namespace uvms::drivers
