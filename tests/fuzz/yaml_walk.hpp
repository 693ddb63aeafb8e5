#pragma once

// Reads every node of a parsed document through ConfigNode's accessors
// (keys, elements, scalar conversions, positions), as a strict loader would
// read any of them. Conversions that do not apply throw ConfigError, which
// is the documented answer; anything else escapes to the fuzzer. Bounded:
// YAML aliases share nodes, so a small file can describe a huge tree.

#include <cstddef>
#include <string>

#include "libuvms/config/config_node.hpp"

namespace uvms::fuzz {

inline void walkYaml(const ConfigNode& node, int depth, std::size_t& budget) {
  if (depth > 32 || budget == 0) {
    return;
  }
  --budget;
  static_cast<void>(node.where());
  try {
    if (node.isMap()) {
      for (const std::string& key : node.keys()) {
        walkYaml(node[key], depth + 1, budget);
      }
    } else if (node.isSequence()) {
      for (const ConfigNode& element : node.elements()) {
        walkYaml(element, depth + 1, budget);
      }
    } else {
      static_cast<void>(node.as<std::string>());
      static_cast<void>(node.as<double>());
    }
  } catch (const ConfigError&) {
  }
  for (const auto convert : {+[](const ConfigNode& n) { static_cast<void>(n.as<int>()); },
                             +[](const ConfigNode& n) { static_cast<void>(n.as<bool>()); }}) {
    try {
      convert(node);
    } catch (const ConfigError&) {
    }
  }
}

}  // namespace uvms::fuzz
