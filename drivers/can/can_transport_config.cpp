#include "drivers/can/can_transport_config.hpp"

#include "drivers/can/slcan_codec.hpp"
#include "drivers/can/slcan_transport.hpp"
#include "drivers/can/socketcan_transport.hpp"
#include "drivers/common/config_int.hpp"
#include "drivers/serial/serial_port.hpp"

namespace uvms::drivers {

CanTransportConfig parseCanTransportConfig(const ConfigNode& node) {
  CanTransportConfig config;
  const auto type = node.get<std::string>("type");
  if (type == "socketcan") {
    node.expectOnly({"type", "interface"});
    config.type = CanTransportConfig::Type::kSocketCan;
    config.interface = node.get<std::string>("interface");
  } else if (type == "slcan") {
    node.expectOnly({"type", "device", "baud", "bitrate"});
    config.type = CanTransportConfig::Type::kSlcan;
    config.device = node.get<std::string>("device");
    config.baud = intInRange(node, "baud", 1200, 4000000, 115200);
    config.bitrate = intInRange(node, "bitrate", 10000, 1000000, 1000000);
    if (slcanBitrateCode(config.bitrate) < 0) {
      node["bitrate"].fail("no slcan S code for " + std::to_string(config.bitrate) +
                           " bit/s (10k, 20k, 50k, 100k, 125k, 250k, 500k, 800k, 1M)");
    }
  } else {
    node["type"].fail("expected 'socketcan' or 'slcan', got '" + type + "'");
  }
  return config;
}

std::unique_ptr<CanTransport> openCanTransport(const CanTransportConfig& config) {
  if (config.type == CanTransportConfig::Type::kSocketCan) {
    return std::make_unique<SocketCanTransport>(config.interface);
  }
  return std::make_unique<SlcanTransport>(std::make_unique<SerialPort>(config.device, config.baud),
                                          config.bitrate);
}

}  // namespace uvms::drivers
