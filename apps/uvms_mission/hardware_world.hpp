#pragma once

// uvms_mission --hardware FILE: the vehicle's devices are the world. The
// hardware YAML (drivers/hardware) opens the Bravo and its F/T sensor, the
// DroneCAN thrusters, the ECA's CiA 402 drives and the CP meter; the
// navigation sensors of navigation.yaml run on its `navigation_sensors:`
// wires (NavSensorSuite under the navigation filter); the camera is the
// driver its `camera:` section (or camera.yaml's `source:`) chooses, and the
// structure is localized on the vision worker thread
// (ThreadedStructureLocalizer). The loop is paced by the vehicle's periodic
// timer on the steady clock. There is no truth in this process: the summary
// gets the vehicle's own estimates and each link's statistics. The Bravo's
// death supervisor is forked first, before any device or thread.

#include <memory>
#include <string>
#include <vector>

#include "apps/common/bravo_death_supervisor.hpp"
#include "apps/common/periodic_timer.hpp"
#include "apps/common/steady_clock.hpp"
#include "apps/uvms_mission/hardware_loop_driver.hpp"
#include "apps/uvms_mission/link_monitor.hpp"
#include "apps/uvms_mission/mission_world.hpp"
#include "drivers/hardware/vehicle_hardware.hpp"
#include "drivers/interfaces/camera_device.hpp"
#include "drivers/nav/filtered_navigation.hpp"
#include "drivers/nav/nav_sensor_suite.hpp"
#include "libuvms/config/config_node.hpp"
#include "mission/runtime/runtime_config.hpp"
#include "mission/runtime/threaded_structure_localizer.hpp"

namespace uvms::apps {

/// MissionWorld over the vehicle's drivers.
class HardwareWorld final : public MissionWorld {
 public:
  /// Validates what the mission needs of `hardware` (every device section:
  /// the survey uses them all; ConfigError naming the file otherwise), then
  /// opens the transports (TransportError naming the wire). `clock`,
  /// `timer` (on that clock) and `overruns` (where late ticks are kept)
  /// must outlive the world.
  HardwareWorld(const ConfigNode& hardware, const mission::RuntimeConfig& config,
                const mission::LocalizerConfig& localizer, const SteadyClock& clock,
                PeriodicTimer& timer, TickOverrunLog& overruns);

  const mission::VehicleDevices& devices() const noexcept override { return devices_; }
  mission::StructureLocalizer& localizer() noexcept override { return *localizer_; }
  const mission::LocalizerObservations& observations() const noexcept override {
    return *localizer_;
  }
  const drivers::CpMeterDevice& cpMeter() noexcept override { return *hw_.cp_meter; }
  const Clock& clock() const noexcept override { return clock_; }
  mission::LoopDriver& loopDriver() noexcept override { return driver_; }
  bool timeIsVirtual() const noexcept override { return false; }
  const std::vector<drivers::sim::MagnetEvent>* magnetEvents() const noexcept override {
    return nullptr;
  }
  std::function<double()> trueCpPotential() const override { return {}; }
  void observe(mission::MissionLoop& loop, const mission::VehicleRuntime& runtime,
               const mission::MissionProgress& progress) override;
  void afterTree(const mission::VehicleRuntime&, std::ostream*) override {}
  void record(const mission::VehicleRuntime& runtime, MissionSummary& summary) override;

 private:
  const SteadyClock& clock_;
  Model model_;
  // Forked before any device or thread (and released after hw_'s stop).
  std::unique_ptr<DeathSupervisor> bravo_supervisor_;
  drivers::VehicleHardware hw_;
  drivers::NavSensorSuite sensors_;
  drivers::FilteredNavigation navigation_;
  std::unique_ptr<drivers::CameraDevice> camera_;
  std::unique_ptr<mission::ThreadedStructureLocalizer> localizer_;
  mission::VehicleDevices devices_;
  HardwareLoopDriver driver_;
  std::unique_ptr<LinkMonitor> links_;
  std::string thruster_bus_, arm_bus_, piston_bus_;

  void fillLinkCounters(std::vector<LinkRecord>& links) const;
};

}  // namespace uvms::apps
