#pragma once

// The devices the control stack drives: the same set whether they are the
// simulator's or the hardware drivers'. Arms are a list of joint devices
// whose joints are named (JointDevice::jointNames): the device bridge wires
// them to the Model by those names, so neither their order nor their split
// into devices is assumed anywhere.

#include <vector>

#include "drivers/interfaces/cp_meter_device.hpp"
#include "drivers/interfaces/force_torque_device.hpp"
#include "drivers/interfaces/joint_device.hpp"
#include "drivers/interfaces/navigation_device.hpp"
#include "drivers/interfaces/thruster_device.hpp"

namespace uvms::mission {

/// References to every device of the vehicle (owned elsewhere, outliving
/// the runtime).
struct VehicleDevices {
  /// Together they drive every joint of the Model exactly once.
  std::vector<drivers::JointDevice*> joints;
  drivers::ThrusterDevice* thrusters = nullptr;
  drivers::ForceTorqueDevice* ft = nullptr;
  drivers::NavigationDevice* navigation = nullptr;
  /// The CP probe's meter, the survey's instrument (optional): started,
  /// awaited at start-up and updated every tick with the others, but its
  /// fault does not hold the vehicle (the CP reading node fails instead).
  drivers::CpMeterDevice* cp_meter = nullptr;

  /// Every device, for start/update/stop/health loops (built at
  /// construction time, never in the tick).
  std::vector<drivers::Device*> all() const;
  /// The devices whose faults latch (hold the vehicle): all() but the CP
  /// meter, in all()'s order.
  std::vector<const drivers::Device*> latching() const;
  /// The devices watched and reported but never latched: the CP meter and
  /// the navigation's sensors (NavigationDevice::sensors).
  std::vector<const drivers::Device*> watchedOnly() const;
};

}  // namespace uvms::mission
