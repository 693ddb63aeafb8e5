#pragma once

// What uvms_mission flies on: the built-in simulator (SimWorld) or the
// vehicle's devices through their drivers (HardwareWorld). Everything else
// in the binary -- the control runtime, the tree, telemetry, the monitor,
// the summary -- is the same code for both; the world supplies the devices,
// the structure localizer, the loop's clock and pace, and what it alone can
// add to the record (the simulator its truth, the hardware its links).

#include <functional>
#include <iosfwd>
#include <vector>

#include "apps/uvms_mission/mission_summary.hpp"
#include "drivers/interfaces/cp_meter_device.hpp"
#include "drivers/sim/magnet.hpp"
#include "libuvms/common/clock.hpp"
#include "mission/runtime/localizer_observations.hpp"
#include "mission/runtime/mission_loop.hpp"
#include "mission/runtime/mission_progress.hpp"
#include "mission/runtime/structure_localizer.hpp"
#include "mission/runtime/vehicle_devices.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace uvms::apps {

/// The devices, localizer and loop driver of one run.
class MissionWorld {
 public:
  virtual ~MissionWorld() = default;

  virtual const mission::VehicleDevices& devices() const noexcept = 0;
  virtual mission::StructureLocalizer& localizer() noexcept = 0;
  virtual const mission::LocalizerObservations& observations() const noexcept = 0;
  virtual const drivers::CpMeterDevice& cpMeter() noexcept = 0;
  /// The mission clock (the tree's and the loop's).
  virtual const Clock& clock() const noexcept = 0;
  virtual mission::LoopDriver& loopDriver() noexcept = 0;
  /// Whether the world's time is virtual (the simulator's lock-step): the
  /// loop may then wait for the log between ticks (LogPace).
  virtual bool timeIsVirtual() const noexcept = 0;

  /// Ground truth for the monitor's records, where the world has it: the
  /// magnet's events (null) and the CP field under the probe's tip (empty).
  virtual const std::vector<drivers::sim::MagnetEvent>* magnetEvents() const noexcept = 0;
  virtual std::function<double()> trueCpPotential() const = 0;

  /// Adds the world's own observers to the loop (truth monitors, link
  /// monitors); `runtime` and `progress` outlive the loop.
  virtual void observe(mission::MissionLoop& loop, const mission::VehicleRuntime& runtime,
                       const mission::MissionProgress& progress) = 0;
  /// Right after the loop, before the mission's end time is taken: what
  /// the world does once the tree has ended (the simulator follows a
  /// vehicle left below the surface as it floats up). `progress` may print.
  virtual void afterTree(const mission::VehicleRuntime& runtime, std::ostream* progress) = 0;
  /// The world's part of the summary: final depth and surfacing, tree end,
  /// links, errors.
  virtual void record(const mission::VehicleRuntime& runtime, MissionSummary& summary) = 0;
};

}  // namespace uvms::apps
