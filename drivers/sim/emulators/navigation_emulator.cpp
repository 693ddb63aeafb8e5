#include "drivers/sim/emulators/navigation_emulator.hpp"

#include <variant>

namespace uvms::drivers::emulators {

NavigationEmulator::NavigationEmulator(NavigationSensors& sensors, const NavSensorsConfig& config)
    : sensors_(sensors), encoder_(config) {}

void NavigationEmulator::connect(NavSensorEmulator& port) noexcept {
  ports_[static_cast<std::size_t>(port.stream())] = &port;
}

void NavigationEmulator::route(NavSensorEmulator& port, double measurement_time,
                               bool encoded) noexcept {
  if (encoded) {
    port.queue(encoded_, measurement_time);
  } else {
    port.countUnencoded();
  }
}

void NavigationEmulator::poll(double now) noexcept {
  imu_.clear();
  aiding_.clear();
  sensors_.poll(now, imu_, aiding_);
  for (std::size_t i = 0; i < aiding_.size(); ++i) {
    const navigation::AidingSample& sample = aiding_[i];
    if (const auto* attitude = std::get_if<navigation::AttitudeSample>(&sample)) {
      attitude_ = *attitude;
    }
    NavSensorEmulator* port = ports_[static_cast<std::size_t>(navStreamOf(sample))];
    if (port == nullptr) {
      ++unrouted_;
      continue;
    }
    const double stamp = navigation::stampOf(sample);
    route(*port, stamp, encoder_.encodeAiding(stamp + port->latency(), sample, encoded_));
  }
  NavSensorEmulator* imu = ports_[static_cast<std::size_t>(NavStream::kImu)];
  for (std::size_t i = 0; i < imu_.size(); ++i) {
    if (imu == nullptr) {
      ++unrouted_;
      continue;
    }
    route(*imu, imu_[i].stamp, encoder_.encodeImu(imu_[i], attitude_, encoded_));
  }
}

}  // namespace uvms::drivers::emulators
