#include "drivers/hardware/navigation_wiring.hpp"

#include <array>
#include <optional>

namespace uvms::drivers {

namespace {

constexpr std::array<const char*, 6> kSensorNames{"imu", "dvl", "ahrs", "gps", "depth", "ins"};

// The link of the sensor `name` in `config`, null when it is not configured.
NavSensorConfig* linkOf(NavSensorsConfig& config, const std::string& name) {
  if (name == "ins") {
    return config.ins ? &config.ins->link : nullptr;
  }
  NavStream stream{};
  return parseNavStream(name, stream) ? config.link(stream) : nullptr;
}

}  // namespace

std::vector<std::pair<std::string, ByteTransportConfig>> navigationTransports(
    const ConfigNode& hardware_root) {
  std::vector<std::pair<std::string, ByteTransportConfig>> out;
  const auto section = hardware_root.optional("navigation_sensors");
  if (!section) {
    return out;
  }
  section->expectOnly({kSensorNames.begin(), kSensorNames.end()});
  for (const std::string& name : section->keys()) {
    out.emplace_back(name, parseByteTransportConfig((*section)[name]));
  }
  return out;
}

NavSensorsConfig navigationSensorsOnHardware(const ConfigNode& sensors,
                                             const ConfigNode& hardware_root) {
  NavSensorsConfig config = NavSensorsConfig::fromConfig(sensors);
  for (const auto& [name, transport] : navigationTransports(hardware_root)) {
    NavSensorConfig* link = linkOf(config, name);
    if (link == nullptr) {
      std::string configured;
      for (const char* known : kSensorNames) {
        if (linkOf(config, known) != nullptr) {
          configured += (configured.empty() ? "" : ", ") + std::string(known);
        }
      }
      hardware_root["navigation_sensors"][name].fail(
          "a wire for a sensor the navigation does not configure (" + sensors.where() +
          " configures: " + (configured.empty() ? "none" : configured) + ")");
    }
    link->transport = transport;
  }
  return config;
}

}  // namespace uvms::drivers
