#include "mission/runtime/vehicle_devices.hpp"

namespace uvms::mission {

std::vector<drivers::Device*> VehicleDevices::all() const {
  std::vector<drivers::Device*> devices(joints.begin(), joints.end());
  devices.insert(devices.end(), {thrusters, ft, navigation});
  if (cp_meter != nullptr) {
    devices.push_back(cp_meter);
  }
  return devices;
}

std::vector<const drivers::Device*> VehicleDevices::latching() const {
  std::vector<const drivers::Device*> devices;
  for (const drivers::Device* device : all()) {
    if (device != cp_meter) {
      devices.push_back(device);
    }
  }
  return devices;
}

std::vector<const drivers::Device*> VehicleDevices::watchedOnly() const {
  std::vector<const drivers::Device*> devices;
  if (cp_meter != nullptr) {
    devices.push_back(cp_meter);
  }
  if (navigation != nullptr) {
    const std::vector<const drivers::Device*> sensors = navigation->sensors();
    devices.insert(devices.end(), sensors.begin(), sensors.end());
  }
  return devices;
}

}  // namespace uvms::mission
