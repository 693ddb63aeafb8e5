#pragma once

// What uvms_mission publishes over LCM and writes to the mission log, taken
// from the vehicle runtime after every control tick (the publisher's rate
// groups decide which samples go out) and from the localizer after every
// processed frame and fit.

#include <cstdint>

#include "apps/telemetry/telemetry_publisher.hpp"
#include "mission/runtime/localizer_observations.hpp"
#include "mission/runtime/mission_progress.hpp"
#include "mission/runtime/vehicle_runtime.hpp"

namespace uvms::apps {

/// Fills the telemetry samples from the runtime and the localizer.
class MissionTelemetry {
 public:
  /// `publisher`, `runtime` and `localizer` must outlive this object.
  /// `contact_threshold` [m/s^2] is the docking detector's threshold shown
  /// beside its signal (the Docking tree's contact_threshold).
  MissionTelemetry(TelemetryPublisher& publisher, const mission::VehicleRuntime& runtime,
                   const mission::MissionProgress& progress,
                   const mission::LocalizerObservations& localizer, double contact_threshold);

  /// After each control tick at `now` [s]. Allocation-free.
  void publishTick(double now) noexcept;
  /// After each tree tick: new detections and fits of the localizer.
  void publishLocalization(double now) noexcept;
  /// Samples the publisher refused (queue full, bad time, stopped); those
  /// skipped because their rate was not due do not count.
  std::uint64_t refused() const noexcept { return refused_; }

 private:
  template <typename Sample>
  void send(double now, const Sample& sample) noexcept;

  TelemetryPublisher& publisher_;
  const mission::VehicleRuntime& runtime_;
  const mission::MissionProgress& progress_;
  const mission::LocalizerObservations& localizer_;
  double contact_threshold_;
  int magnet_frame_;
  int probe_frame_;
  std::uint64_t frames_seen_ = 0;
  std::uint64_t fits_seen_ = 0;
  std::uint64_t refused_ = 0;
  JointStateSample joints_;
  TaskStatusSample tasks_;
};

}  // namespace uvms::apps
