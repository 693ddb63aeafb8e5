#include "apps/uvms_mission/mission_recorder.hpp"

namespace uvms::apps {

MissionRecorder::MissionRecorder(const mission::VehicleRuntime& runtime,
                                 const mission::MissionProgress& progress,
                                 MissionTelemetry& telemetry, MissionMonitor& monitor,
                                 TelemetryPublisher& publisher,
                                 const std::vector<drivers::sim::MagnetEvent>* magnet_events)
    : runtime_(runtime),
      progress_(progress),
      telemetry_(telemetry),
      monitor_(monitor),
      publisher_(publisher),
      magnet_events_(magnet_events) {}

void MissionRecorder::afterControlTick(double now) {
  telemetry_.publishTick(now);
  const mission::TickState& state = runtime_.state();
  MonitorTick tick;
  tick.time = now;
  tick.phase = progress_.phase();
  tick.probe_point = progress_.probePoint();
  tick.touching = state.contact.touching;
  tick.force = state.contact.force;
  tick.desired_force = state.contact.desired_force;
  tick.fault = state.status == mission::TickStatus::kOk ? nullptr : mission::toString(state.status);
  tick.device = state.faulted_device;
  tick.device_reason = state.fault_reason;
  monitor_.recordTick(tick);
  if (magnet_events_ != nullptr) {
    for (; magnet_events_seen_ < magnet_events_->size(); ++magnet_events_seen_) {
      const drivers::sim::MagnetEvent& event = (*magnet_events_)[magnet_events_seen_];
      monitor_.recordMagnetEvent(event.time, drivers::sim::toString(event.type), event.tension,
                                 event.moment);
    }
  }
  flushEvents();
}

void MissionRecorder::afterTreeTick(double now) {
  telemetry_.publishLocalization(now);
  monitor_.setPlannedProbePoints(static_cast<int>(runtime_.structureFix().probes.size()));
}

void MissionRecorder::flushEvents() {
  for (; !monitor_.events().empty(); monitor_.events().pop_front()) {
    const MissionMonitor::Event& event = monitor_.events().front();
    const PublishStatus status = publisher_.publishMissionEvent(
        event.time, event.kind, progress_.phase(), progress_.probePoint(), event.text);
    if (status != PublishStatus::kQueued) {
      ++refused_events_;
    }
  }
}

}  // namespace uvms::apps
