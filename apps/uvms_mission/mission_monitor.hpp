#pragma once

// Follows a running mission for the person watching it and for the summary:
// the phase and probe point (from the runtime's bookkeeping), the contact
// force of every touch (per control tick), which touches succeeded (the
// tree's GoToCompliantPose results), magnet events, held ticks and BT
// errors. It prints progress lines as they happen and assembles the
// MissionSummary at the end.

#include <cstdint>
#include <deque>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apps/telemetry/telemetry_samples.hpp"
#include "apps/uvms_mission/mission_summary.hpp"
#include "mission/bt/observer.hpp"
#include "mission/nodes/robot.hpp"
#include "mission/runtime/device_health_monitor.hpp"

namespace uvms::apps {

/// What the monitor reads from one control tick.
struct MonitorTick {
  double time = 0.0;
  std::string_view phase;
  int probe_point = 0;  ///< 1-based, 0 before the first
  bool touching = false;
  double force = 0.0;          ///< [N] along the probe axis
  double desired_force = 0.0;  ///< [N]
  /// Why the tick held the vehicle; nullptr when it commanded motion.
  const char* fault = nullptr;
  /// With a device fault: the device and the driver's reason (else null).
  const char* device = nullptr;
  const char* device_reason = nullptr;
};

/// Mission progress, per-point force statistics and events of one run.
class MissionMonitor final : public bt::Observer {
 public:
  /// `force_tolerance` [N] is the band the summary judges the settled force
  /// against, `settle_window` [s] the span it is judged over (the compliant
  /// touch's settle time), `control_period` [s] the spacing of recordTick
  /// calls (it sizes the window's storage, and that of the last
  /// kCpWindowSpan of force errors a CP reading's window is judged over).
  /// Progress lines go to `progress` unless null.
  MissionMonitor(double force_tolerance, double settle_window, double control_period,
                 std::ostream* progress);

  /// Every control tick, after the control step. Allocation-free except
  /// when it reports an event (a phase, a probe point, a first fault).
  void recordTick(const MonitorTick& tick);
  /// A settled CP reading, with the simulated field's true potential at the
  /// tip (NaN on the vehicle); a progress line and a mission event.
  void recordCpReading(const mission::CpPointReading& reading, double true_potential);
  /// A change of a device's health (the control tick's DeviceHealthMonitor):
  /// a latch opens a fault record and an error event; the device reporting
  /// ok again while latched, and the mission's clear, are noted on it. A
  /// device that does not latch (`latches` false: watched only) opens its
  /// record, and a warning, when it reports a fault, and closes it when it
  /// reports ok again. `last_feedback` [s] (negative: unknown) dates the
  /// fault's start.
  void recordHealthEvent(double time, std::string_view device, bool latches,
                         mission::HealthChange change, drivers::DeviceState state,
                         std::string_view reason, double last_feedback = -1.0);
  /// A magnet attachment or detachment at `time`.
  void recordMagnetEvent(double time, std::string type, double tension, double moment);
  /// [s] the longest CP settling window the monitor can judge the force over
  /// (RecordCpReading's largest window).
  static constexpr double kCpWindowSpan = 30.0;
  /// How many probe points the localization planned.
  void setPlannedProbePoints(int count) noexcept { summary_.probe_points_planned = count; }
  void addError(std::string message);

  void statusChanged(const bt::StatusChange& event) noexcept override;
  void runtimeError(const bt::RuntimeErrorEvent& event) noexcept override;

  /// Closes the open phase and touch at `time` and returns the summary (the
  /// caller fills outcome, depth, log path and timing).
  MissionSummary& finish(double time);

  const MissionSummary& summary() const noexcept { return summary_; }
  /// A mission event, for the caller to publish (the mission log).
  struct Event {
    double time;
    MissionEventKind kind;
    std::string text;
  };
  /// Events not yet taken; the caller pops them.
  std::deque<Event>& events() noexcept { return events_; }

 private:
  void enterPhase(std::string_view phase, double time);
  void closeTouch();
  ProbePointRecord& point(int index);
  void emit(double time, MissionEventKind kind, std::string text);

  double force_tolerance_;
  double settle_window_;
  std::ostream* progress_;
  MissionSummary summary_;
  std::deque<Event> events_;

  std::string phase_;
  int probe_point_ = 0;
  // The leaf that failed last: when the recovery starts, it is why.
  std::string last_failed_leaf_;
  double last_failure_time_ = 0.0;
  int release_attempts_failed_ = 0;
  double last_time_ = 0.0;
  // The touch in progress: its point, and the (time, force) samples of the
  // settle window.
  bool touching_ = false;
  int touch_point_ = 0;
  bool tracking_ = false;  // the force has reached the band once in this touch
  double squared_error_sum_ = 0.0;
  double contact_squared_error_sum_ = 0.0;
  int contact_in_band_ = 0;
  double contact_start_ = -1.0;  // [s] this touch's first contact, < 0 before it
  // (time, force) of the settle window, oldest first: a ring preallocated
  // for the window at the control rate.
  std::vector<std::pair<double, double>> window_;
  std::size_t window_head_ = 0;
  std::size_t window_size_ = 0;
  // (time, force - desired) of the touches' last kCpWindowSpan, oldest
  // first: a ring preallocated at the control rate.
  std::vector<std::pair<double, double>> recent_errors_;
  std::size_t recent_head_ = 0;
  std::size_t recent_size_ = 0;
};

}  // namespace uvms::apps
