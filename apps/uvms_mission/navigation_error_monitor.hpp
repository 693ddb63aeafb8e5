#pragma once

// How far the navigation filter's estimate was from the simulator's truth
// over a run: the monitor's view, never the controller's. The estimate's
// frame starts wherever the filter initialized it (at its origin, without a
// position fix below the surface), so the position error is measured from
// that first offset, which is reported apart: it is the drift of the
// estimate, base_link in NED. Heading error is absolute (the INS's heading
// is north-referenced), the yaw difference wrapped to (-pi, pi].

#include "apps/uvms_mission/mission_summary.hpp"
#include "drivers/sim/plant.hpp"
#include "mission/runtime/mission_loop.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace uvms::apps {

/// A loop observer comparing the runtime's pose with the plant's.
class NavigationErrorMonitor final : public mission::LoopObserver {
 public:
  /// Both must outlive the monitor.
  NavigationErrorMonitor(const mission::VehicleRuntime& runtime,
                         const drivers::sim::Plant& plant) noexcept
      : runtime_(runtime), plant_(plant) {}

  /// Accumulates the errors of a tick that controlled the vehicle.
  void afterControlTick(double now) override;
  void afterTreeTick(double) override {}

  /// The statistics so far (zero samples: no tick was controlled).
  NavigationErrorRecord record() const;

 private:
  const mission::VehicleRuntime& runtime_;
  const drivers::sim::Plant& plant_;
  long samples_ = 0;
  double position_squares_ = 0.0, position_max_ = 0.0;
  double heading_squares_ = 0.0, heading_max_ = 0.0;
  double velocity_squares_ = 0.0;
  Eigen::Vector3d first_error_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_error_ = Eigen::Vector3d::Zero();
  double max_position_stddev_ = 0.0;
};

}  // namespace uvms::apps
