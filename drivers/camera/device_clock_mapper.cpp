#include "drivers/camera/device_clock_mapper.hpp"

#include <algorithm>

namespace uvms::drivers {

double DeviceClockMapper::map(double device_time, double arrival) noexcept {
  const double observed = arrival - device_time;
  if (!started_ || device_time < last_device_time_) {
    offset_ = observed;
  } else {
    offset_ = std::min(offset_ + max_drift_ * (device_time - last_device_time_), observed);
  }
  last_device_time_ = device_time;
  started_ = true;
  return device_time + offset_;
}

}  // namespace uvms::drivers
