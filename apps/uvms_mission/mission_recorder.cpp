#include "apps/uvms_mission/mission_recorder.hpp"

#include <limits>
#include <utility>

namespace uvms::apps {

MissionRecorder::MissionRecorder(const mission::VehicleRuntime& runtime,
                                 const mission::MissionProgress& progress,
                                 MissionTelemetry& telemetry, MissionMonitor& monitor,
                                 TelemetryPublisher& publisher,
                                 const std::vector<drivers::sim::MagnetEvent>* magnet_events,
                                 LogPace pace, std::function<double()> true_cp_potential)
    : runtime_(runtime),
      progress_(progress),
      telemetry_(telemetry),
      monitor_(monitor),
      publisher_(publisher),
      pace_(pace),
      magnet_events_(magnet_events),
      true_cp_potential_(std::move(true_cp_potential)) {}

void MissionRecorder::afterControlTick(double now) {
  telemetry_.publishTick(now);
  flushHealthEvents();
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
  if (pace_ == LogPace::kWaitForTheLog) {
    publisher_.awaitRoom();
  }
}

void MissionRecorder::afterTreeTick(double now) {
  telemetry_.publishLocalization(now);
  monitor_.setPlannedProbePoints(static_cast<int>(runtime_.structureFix().probes.size()));
  const std::vector<mission::CpPointReading>& readings = progress_.cpReadings();
  for (; cp_readings_seen_ < readings.size(); ++cp_readings_seen_) {
    const mission::CpPointReading& reading = readings[cp_readings_seen_];
    monitor_.recordCpReading(reading, true_cp_potential_
                                          ? true_cp_potential_()
                                          : std::numeric_limits<double>::quiet_NaN());
    CpReadingSample sample;
    sample.probe_point_index = reading.point;
    sample.potential = reading.potential;
    sample.spread = reading.spread;
    sample.drift = reading.drift;
    sample.samples = reading.samples;
    sample.window_start = reading.window_start;
    sample.force_mean = reading.force_mean;
    sample.force_min = reading.force_min;
    sample.force_max = reading.force_max;
    sample.angle = reading.location.angle;
    sample.height = reading.location.height;
    sample.reference_electrode.assign(reading.reference_electrode);
    if (publisher_.publish(reading.time, sample) != PublishStatus::kQueued) {
      ++refused_events_;
    }
  }
  flushEvents();
}

void MissionRecorder::flushHealthEvents() {
  const mission::DeviceHealthMonitor& health = runtime_.pipeline().health();
  const mission::SafePhase safe_phase = runtime_.state().safe_state.phase;
  for (; health_seen_ < health.eventCount(); ++health_seen_) {
    const mission::HealthEvent* event = health.event(health_seen_);
    if (event == nullptr) {
      ++lost_health_events_;
      continue;
    }
    DeviceHealthSample sample;
    sample.device.assign(health.name(event->device));
    sample.change.assign(mission::toString(event->change));
    sample.state.assign(drivers::toString(event->state));
    sample.reason.assign(event->state == drivers::DeviceState::kOk &&
                                 event->change == mission::HealthChange::kReported
                             ? ""
                             : event->reason);
    sample.latched = event->latched;
    sample.phase.assign(progress_.phase());
    sample.safe_phase.assign(mission::toString(safe_phase));
    if (publisher_.publish(event->time, sample) != PublishStatus::kQueued) {
      ++refused_events_;
    }
    monitor_.recordHealthEvent(event->time, health.name(event->device),
                               health.latches(event->device), event->change, event->state,
                               event->reason, event->last_feedback);
  }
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
