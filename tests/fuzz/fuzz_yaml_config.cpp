// YAML configuration (libuvms/config/config_node.hpp) and a strict loader
// on it: the input parsed by ConfigNode::parse, every node read through
// ConfigNode's accessors, then the input read as the hardware YAML
// (girona1000_hw.yaml) by the section parsers openVehicleHardware runs
// before it opens anything: can_buses, bravo, thrusters, eca_arm,
// eca_piston, cp_meter. Every rejection must be a ConfigError (anything
// else is a finding) whose message starts with the source name; whatever is
// accepted holds finite, positive periods and timeouts.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "drivers/can/can_transport_config.hpp"
#include "drivers/can/cia402_config.hpp"
#include "drivers/can/dronecan_thrusters.hpp"
#include "drivers/cp/cp_meter_config.hpp"
#include "drivers/serial/bravo_config.hpp"
#include "libuvms/config/config_node.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/girona1000.hpp"
#include "tests/fuzz/yaml_walk.hpp"

namespace {

using namespace uvms;
using namespace uvms::drivers;

constexpr const char* kSource = "fuzz_hw.yaml";

bool positive(double value) {
  return std::isfinite(value) && value > 0.0;
}

// Runs one section parser; its ConfigError must name the file.
void section(const ConfigNode& root, const char* key,
             const std::function<void(const ConfigNode&)>& parse) {
  const auto node = root.optional(key);
  if (!node) {
    return;
  }
  try {
    parse(*node);
  } catch (const ConfigError& error) {
    UVMS_FUZZ_CHECK(std::string(error.what()).rfind(kSource, 0) == 0);
  }
}

void readHardware(const ConfigNode& root) {
  const Model& model = fuzz::girona1000();
  section(root, "can_buses", [](const ConfigNode& buses) {
    for (const std::string& name : buses.keys()) {
      const CanTransportConfig bus = parseCanTransportConfig(buses[name]);
      UVMS_FUZZ_CHECK(bus.bitrate > 0);
    }
  });
  section(root, "bravo", [&](const ConfigNode& node) {
    const BravoConfig bravo = parseBravoConfig(node, model);
    UVMS_FUZZ_CHECK(positive(bravo.watchdog_timeout) && !bravo.joints.empty());
  });
  section(root, "thrusters", [](const ConfigNode& node) {
    const DroneCanThrustersConfig thrusters = parseDroneCanThrustersConfig(node);
    UVMS_FUZZ_CHECK(positive(thrusters.status_timeout) && positive(thrusters.node_status_period));
  });
  for (const char* key : {"eca_arm", "eca_piston"}) {
    section(root, key, [&](const ConfigNode& node) {
      const Cia402Config drives = parseCia402Config(node, model, key);
      UVMS_FUZZ_CHECK(positive(drives.heartbeat_period) && positive(drives.sdo_timeout));
      for (const Cia402JointConfig& joint : drives.joints) {
        UVMS_FUZZ_CHECK(std::isfinite(joint.counts_per_unit) && joint.counts_per_unit != 0.0);
        UVMS_FUZZ_CHECK(std::isfinite(joint.velocity_counts_per_unit) &&
                        joint.velocity_counts_per_unit != 0.0);
      }
    });
  }
  section(root, "cp_meter", [](const ConfigNode& node) {
    const CpMeterConfig meter = loadCpMeterConfig(node);
    UVMS_FUZZ_CHECK(positive(meter.watchdog_timeout) && !meter.reference_electrode.empty());
    UVMS_FUZZ_CHECK(meter.line.potential_index >= 0 &&
                    static_cast<std::size_t>(meter.line.potential_index) <
                        meter.line.fields.size());
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::optional<ConfigNode> root;
  try {
    root = ConfigNode::parse(text, kSource);
  } catch (const ConfigError& error) {
    UVMS_FUZZ_CHECK(std::string(error.what()).rfind(kSource, 0) == 0);
    return 0;
  }
  std::size_t budget = 4096;
  fuzz::walkYaml(*root, 0, budget);
  if (root->isMap()) {
    readHardware(*root);
  }
  return 0;
}
