#pragma once

// uvms_mission --sim: the built-in simulator is the world. The controller
// flies on the navigation filter over the simulated sensors and localizes
// the structure in lock-step on the loop's thread (reproducible runs); the
// plant's truth reaches only the monitors (navigation error, body contacts,
// the magnet's events, the CP field) and the summary's tree-end record.

#include <memory>
#include <optional>
#include <string>

#include "apps/common/periodic_timer.hpp"
#include "apps/uvms_mission/body_contact_monitor.hpp"
#include "apps/uvms_mission/mission_world.hpp"
#include "apps/uvms_mission/navigation_error_monitor.hpp"
#include "apps/uvms_mission/sim_loop_driver.hpp"
#include "drivers/nav/filtered_navigation.hpp"
#include "drivers/nav/nav_sample_recorder.hpp"
#include "drivers/nav/recording_navigation_sensors.hpp"
#include "drivers/sim/plant_parameters.hpp"
#include "drivers/sim/scenario.hpp"
#include "drivers/sim/simulator.hpp"
#include "mission/runtime/camera_structure_localizer.hpp"
#include "mission/runtime/runtime_config.hpp"

namespace uvms::apps {

/// MissionWorld over a Simulator.
class SimWorld final : public MissionWorld {
 public:
  /// `plant_model` and `plant` are the simulator's own (the "true" robot),
  /// referenced by the simulator;
  /// `record_nav_path` (optional, must not exist) records the simulated
  /// sensors' streams; `timer` (optional) paces the loop to the wall clock.
  /// Everything referenced must outlive the world.
  SimWorld(const mission::RuntimeConfig& config, const mission::LocalizerConfig& localizer,
           const Model& plant_model, const drivers::sim::PlantParameters& plant,
           const drivers::sim::Scenario& scenario,
           const std::optional<std::string>& record_nav_path, PeriodicTimer* timer);

  const mission::VehicleDevices& devices() const noexcept override { return devices_; }
  mission::StructureLocalizer& localizer() noexcept override { return localizer_; }
  const mission::LocalizerObservations& observations() const noexcept override {
    return localizer_;
  }
  const drivers::CpMeterDevice& cpMeter() noexcept override { return sim_.cpMeter(); }
  const Clock& clock() const noexcept override { return sim_.clock(); }
  mission::LoopDriver& loopDriver() noexcept override { return driver_; }
  bool timeIsVirtual() const noexcept override { return true; }
  const std::vector<drivers::sim::MagnetEvent>* magnetEvents() const noexcept override {
    return &sim_.magnetEvents();
  }
  std::function<double()> trueCpPotential() const override {
    return [this] { return sim_.cpPotentialAtTip(); };
  }
  void observe(mission::MissionLoop& loop, const mission::VehicleRuntime& runtime,
               const mission::MissionProgress& progress) override;
  void afterTree(const mission::VehicleRuntime& runtime, std::ostream* progress) override;
  void record(const mission::VehicleRuntime& runtime, MissionSummary& summary) override;

 private:
  drivers::sim::Simulator sim_;
  mission::CameraStructureLocalizer localizer_;
  std::optional<drivers::NavSampleRecorder> nav_recorder_;
  std::optional<drivers::RecordingNavigationSensors> recorded_sensors_;
  std::optional<drivers::FilteredNavigation> navigation_;
  mission::VehicleDevices devices_;
  SimLoopDriver driver_;
  std::unique_ptr<NavigationErrorMonitor> navigation_errors_;
  std::unique_ptr<BodyContactMonitor> body_contacts_;
  TreeEndRecord tree_end_;
  AfterTreeRecord after_tree_;
};

}  // namespace uvms::apps
