#include "apps/uvms_mission/sim_world.hpp"

#include <filesystem>
#include <ostream>

#include "apps/common/cli.hpp"
#include "drivers/sim/sim_navigation_sensors.hpp"

namespace uvms::apps {
namespace {

// [s] how long a vehicle left with its thrusters off is followed as it
// floats up (5 N of net buoyancy lift it at about 6 cm/s).
constexpr double kFloatUpTime = 600.0;

}  // namespace

SimWorld::SimWorld(const mission::RuntimeConfig& config, const mission::LocalizerConfig& localizer,
                   const Model& plant_model, const drivers::sim::PlantParameters& plant,
                   const drivers::sim::Scenario& scenario,
                   const std::optional<std::string>& record_nav_path, PeriodicTimer* timer)
    : sim_(plant_model, plant, scenario),
      // The camera's health reads the newest exposure: idle frames are not rendered.
      localizer_(
          localizer, [this](drivers::CameraFrame& frame) { return sim_.camera().tryGrab(frame); },
          [this] { return sim_.camera().newestExposure(); }, plant.camera_frame_timeout,
          sim_.clock()),
      driver_(sim_, timer) {
  devices_.joints = {&sim_.ecaArm(), &sim_.bravoArm(), &sim_.piston()};
  devices_.thrusters = &sim_.thrusters();
  devices_.ft = &sim_.forceTorque();
  devices_.cp_meter = &sim_.cpMeter();
  // The controller's pose is the navigation filter's, over the simulated
  // sensors: the plant's truth reaches only the monitor and the summary.
  sim_.navigationSensors().setDriverSettings(drivers::sim::driverSettings(config.navigation));
  drivers::NavigationSensors* sensors = &sim_.navigationSensors();
  if (record_nav_path) {
    if (std::filesystem::exists(*record_nav_path)) {
      throw UsageError("--record-nav: '" + *record_nav_path +
                       "' exists (a recording is never overwritten)");
    }
    nav_recorder_.emplace(*record_nav_path,
                          drivers::NavSensorsConfig::fromConfig(config.navigation["sensors"]));
    recorded_sensors_.emplace(sim_.navigationSensors(), *nav_recorder_);
    sensors = &*recorded_sensors_;
  }
  navigation_.emplace(*sensors, config.navigation);
  devices_.navigation = &*navigation_;
}

void SimWorld::observe(mission::MissionLoop& loop, const mission::VehicleRuntime& runtime,
                       const mission::MissionProgress& progress) {
  navigation_errors_ = std::make_unique<NavigationErrorMonitor>(runtime, sim_.plant());
  loop.addObserver(*navigation_errors_);
  body_contacts_ = std::make_unique<BodyContactMonitor>(sim_, progress, runtime.controlPeriod());
  loop.addObserver(*body_contacts_);
}

void SimWorld::afterTree(const mission::VehicleRuntime& runtime, std::ostream* progress) {
  const double dt = runtime.controlPeriod();
  const drivers::sim::Plant& plant = sim_.plant();
  TreeEndRecord& tree_end = tree_end_;
  tree_end.time = sim_.clock().now();
  tree_end.depth = plant.state().position.z();
  tree_end.surfaced = tree_end.depth <= kSurfacedDepth;
  tree_end.magnet_attached = plant.magnet().attached();
  tree_end.piston = plant.pistonExtension();
  tree_end.arm_fold_error = plant.armFoldError();
  tree_end.arms_folded = tree_end.arm_fold_error <= kArmsFoldedTolerance;
  AfterTreeRecord& after_tree = after_tree_;
  // A mission that ended below the surface (time limit, or a recovery that
  // could not finish its ascent) leaves the thrusters off: the vehicle is
  // trimmed positively buoyant and floats up, the fail-safe of the vehicle.
  if (plant.state().position.z() > kSurfacedDepth) {
    if (progress != nullptr) {
      *progress << "thrusters off: the vehicle floats up" << std::endl;
    }
    const double give_up = sim_.clock().now() + kFloatUpTime;
    while (plant.state().position.z() > kSurfacedDepth && sim_.clock().now() < give_up) {
      sim_.step(dt);
    }
    after_tree.floated_up = true;
    after_tree.duration = sim_.clock().now() - tree_end.time;
  }
}

void SimWorld::record(const mission::VehicleRuntime& /*runtime*/, MissionSummary& summary) {
  const drivers::sim::Plant& plant = sim_.plant();
  summary.world = "simulator";
  summary.tree_end = tree_end_;
  summary.after_tree = after_tree_;
  summary.final_depth = plant.state().position.z();
  summary.surfaced = summary.final_depth <= kSurfacedDepth;
  summary.navigation = navigation_errors_->record();
  summary.body_contacts = body_contacts_->records();
  summary.magnet_peak_moment = plant.magnet().peakMoment();
  if (const std::uint64_t lost = sim_.navigationSensors().overflows(); lost > 0) {
    summary.errors.push_back(std::to_string(lost) +
                             " simulated navigation sample(s) lost: too many in flight");
  }
  if (nav_recorder_ && (!nav_recorder_->flush() || nav_recorder_->failures() > 0)) {
    summary.errors.push_back("the navigation recording lost " +
                             std::to_string(nav_recorder_->failures()) +
                             " sample(s) or failed to flush");
  }
}

}  // namespace uvms::apps
