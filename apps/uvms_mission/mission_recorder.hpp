#pragma once

// What uvms_mission does around each tick of the mission loop: telemetry
// and the mission log (MissionTelemetry), the monitor's per-tick record and
// its events, every device-health transition (the UVMS_HEALTH channel and
// the monitor's fault records), and, on the simulator, the magnet's
// attach/detach events.

#include <cstddef>
#include <functional>
#include <vector>

#include "apps/telemetry/telemetry_publisher.hpp"
#include "apps/uvms_mission/mission_monitor.hpp"
#include "apps/uvms_mission/mission_telemetry.hpp"
#include "drivers/sim/simulator.hpp"
#include "mission/runtime/mission_loop.hpp"
#include "mission/runtime/mission_progress.hpp"

namespace uvms::apps {

/// Whether the loop may wait for the mission log: on the simulator, whose
/// time is virtual, it waits rather than drop a sample; on the vehicle the
/// control tick never waits, and a full queue drops and counts.
enum class LogPace { kNeverWait, kWaitForTheLog };

/// The loop observer of uvms_mission.
class MissionRecorder final : public mission::LoopObserver {
 public:
  /// `magnet_events` is the simulator's event list (null on the vehicle);
  /// `pace` whether the loop may wait for the log after each control tick
  /// (MissionWorld::timeIsVirtual); `true_cp_potential` the simulated field
  /// under the probe's tip now [V] (empty on the vehicle), for the
  /// monitor's record of each CP reading. Everything must outlive the
  /// recorder.
  MissionRecorder(const mission::VehicleRuntime& runtime, const mission::MissionProgress& progress,
                  MissionTelemetry& telemetry, MissionMonitor& monitor,
                  TelemetryPublisher& publisher,
                  const std::vector<drivers::sim::MagnetEvent>* magnet_events, LogPace pace,
                  std::function<double()> true_cp_potential = {});

  void afterControlTick(double now) override;
  void afterTreeTick(double now) override;
  /// Publishes the monitor's events still pending (at the end of a run).
  void flushEvents();
  /// Publishes the health transitions not yet published (after each control
  /// tick; also at the end of a run, for a start that failed).
  void flushHealthEvents();
  /// Health transitions overwritten in the runtime's ring before they were read.
  long lostHealthEvents() const noexcept { return lost_health_events_; }
  /// Mission events and CP readings the publisher refused (queue full, stopped).
  std::size_t refusedEvents() const noexcept { return refused_events_; }

 private:
  const mission::VehicleRuntime& runtime_;
  const mission::MissionProgress& progress_;
  MissionTelemetry& telemetry_;
  MissionMonitor& monitor_;
  TelemetryPublisher& publisher_;
  const LogPace pace_;
  const std::vector<drivers::sim::MagnetEvent>* magnet_events_;
  std::function<double()> true_cp_potential_;
  std::size_t magnet_events_seen_ = 0;
  std::size_t cp_readings_seen_ = 0;
  long health_seen_ = 0;
  long lost_health_events_ = 0;
  std::size_t refused_events_ = 0;
};

}  // namespace uvms::apps
