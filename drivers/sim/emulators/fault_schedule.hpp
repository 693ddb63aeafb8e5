#pragma once

// A scripted schedule of wire faults for the emulated devices, from YAML:
//
//   faults:
//     - {at: 5.0, target: bravo, fault: silent, duration: 2.0}
//     - {at: 8.0, target: esc3, fault: fault}
//     - {at: 9.0, target: drive5, fault: late, delay: 0.3}
//     - {at: 10.0, target: "bus:arm", fault: silent}
//     - {at: 12.0, target: esc3, fault: clear}
//
// `at` [s] is emulator time (0 at its start); `target` a device name
// (esc<index>, drive<node>, bravo, bravo_ft, the navigation sensors imu,
// dvl, ahrs, gps, depth, and cp_meter) or "bus:<name>" for every device on
// a CAN bus of the hardware YAML; `fault` silent, late (needs `delay` [s] >
// 0), corrupt, fault (refused for a device with no fault report on its
// wire: the navigation sensors and the meter) or clear (device_faults.hpp);
// `duration` [s] (optional, not for clear) ends that fault again. Entries
// are applied in time order (the file's order for equal times).

#include <map>
#include <string>
#include <vector>

#include "drivers/sim/emulators/emulated_device.hpp"
#include "libuvms/config/config_node.hpp"

namespace uvms::drivers::emulators {

/// The devices each target name stands for.
using FaultTargets = std::map<std::string, std::vector<EmulatedDevice*>>;

/// A loaded, resolved schedule, played on the injected clock.
class FaultSchedule {
 public:
  /// Reads the `faults:` list of `root`; an unknown key, a missing or
  /// negative time, an unknown target or fault kind is a ConfigError with
  /// the file, line and key. `targets` must outlive the schedule.
  FaultSchedule(const ConfigNode& root, const FaultTargets& targets);
  FaultSchedule() = default;

  /// Applies every change due at `now` [s]. Allocation-free.
  void update(double now) noexcept;
  /// Changes applied so far.
  std::size_t applied() const noexcept { return next_; }
  std::size_t size() const noexcept { return changes_.size(); }

 private:
  struct Change {
    double at = 0.0;
    const std::vector<EmulatedDevice*>* devices = nullptr;
    FaultKind kind = FaultKind::kClear;
    bool on = true;  ///< false: the end of a fault with a duration
    double delay = 0.0;
  };
  std::vector<Change> changes_;
  std::size_t next_ = 0;
};

}  // namespace uvms::drivers::emulators
