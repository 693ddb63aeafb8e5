#pragma once

// Integer configuration values (device IDs, node IDs, ports) read as YAML
// integers, so that hexadecimal like 0x0D is accepted and 13.5 is refused.

#include <string>

#include "libuvms/config/config_node.hpp"

namespace uvms::drivers {

/// The integer at `key`, which must lie in [lo, hi]; otherwise ConfigError.
int intInRange(const ConfigNode& node, const std::string& key, int lo, int hi);
/// Same, with `default_value` when the key is absent.
int intInRange(const ConfigNode& node, const std::string& key, int lo, int hi, int default_value);

}  // namespace uvms::drivers
