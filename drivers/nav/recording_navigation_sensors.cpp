#include "drivers/nav/recording_navigation_sensors.hpp"

namespace uvms::drivers {

void RecordingNavigationSensors::poll(double now, ImuQueue& imu, AidingQueue& aiding) noexcept {
  const std::size_t imu_before = imu.size();
  const std::size_t aiding_before = aiding.size();
  sensors_.poll(now, imu, aiding);
  for (std::size_t i = aiding_before; i < aiding.size(); ++i) {
    if (const auto* attitude = std::get_if<navigation::AttitudeSample>(&aiding[i])) {
      attitude_ = *attitude;
    }
    if (!recorder_.recordAiding(now, aiding[i])) {
      ++failures_;
    }
  }
  for (std::size_t i = imu_before; i < imu.size(); ++i) {
    if (!recorder_.recordImu(now, imu[i], attitude_)) {
      ++failures_;
    }
  }
}

}  // namespace uvms::drivers
