#include "drivers/serial/transport_config.hpp"

#include "drivers/common/config_int.hpp"
#include "drivers/serial/serial_port.hpp"
#include "drivers/serial/transport_error.hpp"
#include "drivers/serial/udp_transport.hpp"

namespace uvms::drivers {

ByteTransportConfig parseByteTransportConfig(const ConfigNode& node) {
  ByteTransportConfig config;
  const auto type = node.get<std::string>("type");
  if (type == "serial") {
    node.expectOnly({"type", "device", "baud"});
    config.type = ByteTransportConfig::Type::kSerial;
    config.device = node.get<std::string>("device");
    config.baud = intInRange(node, "baud", 1200, 4000000, 115200);
    try {
      baudToSpeed(config.baud);
    } catch (const TransportError&) {
      node["baud"].fail("unsupported baud rate " + std::to_string(config.baud));
    }
  } else if (type == "udp") {
    node.expectOnly({"type", "address", "port", "local_port"});
    config.type = ByteTransportConfig::Type::kUdp;
    config.address = node.get<std::string>("address");
    config.port = intInRange(node, "port", 1, 65535);
    config.local_port = intInRange(node, "local_port", 0, 65535, 0);
  } else {
    node["type"].fail("expected 'serial' or 'udp', got '" + type + "'");
  }
  return config;
}

std::unique_ptr<ByteTransport> openByteTransport(const ByteTransportConfig& config) {
  if (config.type == ByteTransportConfig::Type::kSerial) {
    return std::make_unique<SerialPort>(config.device, config.baud);
  }
  return std::make_unique<UdpTransport>(config.address, config.port, config.local_port);
}

}  // namespace uvms::drivers
