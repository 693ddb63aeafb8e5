#include "apps/uvms_mission/mission_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "mission/bt/node.hpp"

namespace uvms::apps {
namespace {

// Contact begins at this share of the desired force: below it the probe is
// still arriving (the FT's noise is 0.25 N, 1.25 % of 20 N).
constexpr double kContactFraction = 0.1;

}  // namespace

MissionMonitor::MissionMonitor(double force_tolerance, double settle_window, double control_period,
                               std::ostream* progress)
    : force_tolerance_(force_tolerance),
      settle_window_(settle_window),
      progress_(progress),
      window_(static_cast<std::size_t>(std::ceil(settle_window / control_period)) + 2),
      recent_errors_(static_cast<std::size_t>(std::ceil(kCpWindowSpan / control_period)) + 2) {}

void MissionMonitor::emit(double time, MissionEventKind kind, std::string text) {
  if (progress_ != nullptr) {
    *progress_ << '[' << std::fixed << std::setprecision(1) << std::setw(7) << time << " s] "
               << text << std::endl;
  }
  events_.push_back({time, kind, std::move(text)});
}

ProbePointRecord& MissionMonitor::point(int index) {
  while (static_cast<int>(summary_.probe_points.size()) < index) {
    ProbePointRecord record;
    record.index = static_cast<int>(summary_.probe_points.size()) + 1;
    record.force_tolerance = force_tolerance_;
    summary_.probe_points.push_back(record);
  }
  return summary_.probe_points[static_cast<std::size_t>(index - 1)];
}

void MissionMonitor::enterPhase(std::string_view phase, double time) {
  if (!summary_.phases.empty()) {
    PhaseRecord& open = summary_.phases.back();
    open.duration = time - open.start;
  }
  const std::string failed_phase = phase_;
  phase_ = phase;
  summary_.phases.push_back({phase_, time, 0.0});
  emit(time, MissionEventKind::kPhaseStarted, "phase " + phase_);
  if (phase_ == "abort" && !summary_.recovered) {
    summary_.recovered = true;
    std::ostringstream text;
    text << "phase " << failed_phase << " failed";
    if (!last_failed_leaf_.empty()) {
      text << ": " << last_failed_leaf_ << " failed at " << std::fixed << std::setprecision(1)
           << last_failure_time_ << " s";
    }
    summary_.abort_cause = text.str();
    emit(time, MissionEventKind::kAbort, summary_.abort_cause);
  }
}

void MissionMonitor::recordTick(const MonitorTick& tick) {
  last_time_ = tick.time;
  if (tick.phase != phase_ && !tick.phase.empty()) {
    enterPhase(tick.phase, tick.time);
  }
  if (tick.probe_point != probe_point_) {
    probe_point_ = tick.probe_point;
    if (probe_point_ > 0) {
      point(probe_point_);
      std::ostringstream text;
      text << "probe point " << probe_point_ << " of " << summary_.probe_points_planned;
      emit(tick.time, MissionEventKind::kInfo, text.str());
    }
  }
  if (tick.fault != nullptr) {
    if (summary_.tick_faults == 0) {
      std::ostringstream what;
      what << tick.fault;
      if (tick.device != nullptr) {
        what << " (" << tick.device << ": " << (tick.device_reason ? tick.device_reason : "?")
             << ")";
      }
      summary_.first_fault = what.str() + " at " + std::to_string(tick.time) + " s";
      emit(tick.time, MissionEventKind::kError, "control tick held the vehicle: " + what.str());
    }
    ++summary_.tick_faults;
  }

  if (tick.touching && !touching_ && probe_point_ > 0) {
    touching_ = true;
    touch_point_ = probe_point_;
    tracking_ = false;
    window_size_ = 0;
    ProbePointRecord& record = point(touch_point_);
    squared_error_sum_ = record.rms_error * record.rms_error * record.samples;
    contact_squared_error_sum_ =
        record.contact_rms_error * record.contact_rms_error * record.contact_samples;
    contact_in_band_ = static_cast<int>(
        std::lround(record.in_band_fraction * static_cast<double>(record.contact_samples)));
    contact_start_ = -1.0;
    record.time_to_band = -1.0;
    ++record.attempts;
    record.desired_force = tick.desired_force;
  } else if (!tick.touching && touching_) {
    closeTouch();
  }
  if (!touching_) {
    return;
  }
  ProbePointRecord& record = point(touch_point_);
  record.peak_force = std::max(record.peak_force, tick.force);
  const double error = tick.force - tick.desired_force;
  if (recent_size_ == recent_errors_.size()) {
    recent_head_ = (recent_head_ + 1) % recent_errors_.size();
    --recent_size_;
  }
  recent_errors_[(recent_head_ + recent_size_) % recent_errors_.size()] = {tick.time, error};
  ++recent_size_;
  // The error is tracked from the first entry into the band: before it, the
  // probe is still travelling to the surface and the force rising, which
  // says how far the pre-touch pose was, not how well force is controlled.
  const bool in_band = std::abs(error) <= force_tolerance_;
  if (contact_start_ < 0.0 && tick.force >= kContactFraction * tick.desired_force) {
    contact_start_ = tick.time;
  }
  if (contact_start_ >= 0.0) {
    ++record.contact_samples;
    contact_squared_error_sum_ += error * error;
    contact_in_band_ += in_band ? 1 : 0;
    record.contact_rms_error = std::sqrt(contact_squared_error_sum_ / record.contact_samples);
    record.in_band_fraction =
        static_cast<double>(contact_in_band_) / static_cast<double>(record.contact_samples);
    record.overshoot = std::max(record.overshoot, tick.force - tick.desired_force);
    if (in_band && record.time_to_band < 0.0) {
      record.time_to_band = tick.time - contact_start_;
    }
  }
  tracking_ = tracking_ || in_band;
  if (tracking_) {
    ++record.samples;
    squared_error_sum_ += error * error;
    record.rms_error = std::sqrt(squared_error_sum_ / record.samples);
  }
  if (window_size_ == window_.size()) {
    window_head_ = (window_head_ + 1) % window_.size();
    --window_size_;
  }
  window_[(window_head_ + window_size_) % window_.size()] = {tick.time, tick.force};
  ++window_size_;
  while (window_[window_head_].first < tick.time - settle_window_ + 1e-9) {
    window_head_ = (window_head_ + 1) % window_.size();
    --window_size_;
  }
}

void MissionMonitor::closeTouch() {
  touching_ = false;
  if (window_size_ == 0) {
    return;
  }
  ProbePointRecord& record = point(touch_point_);
  double sum = 0.0;
  record.settled_min = window_[window_head_].second;
  record.settled_max = record.settled_min;
  for (std::size_t i = 0; i < window_size_; ++i) {
    const double force = window_[(window_head_ + i) % window_.size()].second;
    sum += force;
    record.settled_min = std::min(record.settled_min, force);
    record.settled_max = std::max(record.settled_max, force);
  }
  record.settled_mean = sum / static_cast<double>(window_size_);
  record.within_band = record.settled_min >= record.desired_force - force_tolerance_ &&
                       record.settled_max <= record.desired_force + force_tolerance_;
}

void MissionMonitor::recordCpReading(const mission::CpPointReading& reading,
                                     double true_potential) {
  CpReadingRecord record{reading, true_potential};
  if (reading.point > 0) {
    // The window's force at the control rate, from the touch's recent ticks
    // (the node's own figures are at the tree's ticks).
    ProbePointRecord& probe = point(reading.point);
    for (std::size_t i = 0; i < recent_size_; ++i) {
      const auto& [t, error] = recent_errors_[(recent_head_ + i) % recent_errors_.size()];
      if (t >= reading.window_start - 1e-9 && t <= reading.time + 1e-9) {
        probe.cp_window_force_error = std::max(probe.cp_window_force_error, std::abs(error));
      }
    }
  }
  std::ostringstream text;
  text << "CP reading at probe point " << reading.point << ": " << std::fixed
       << std::setprecision(4) << reading.potential << " V vs " << reading.reference_electrode
       << " (spread " << std::setprecision(1) << reading.spread * 1e3 << " mV)";
  emit(reading.time, MissionEventKind::kInfo, text.str());
  summary_.cp_readings.push_back(std::move(record));
}

void MissionMonitor::recordMagnetEvent(double time, std::string type, double tension,
                                       double moment) {
  MagnetRecord record{time, std::move(type), phase_, probe_point_, tension, moment};
  const bool detached = record.type.rfind("detached", 0) == 0;
  if (detached) {
    ++summary_.detachments;
  }
  std::ostringstream text;
  text << "magnet " << record.type << " (tension " << std::setprecision(3) << tension
       << " N, moment " << moment << " N m)";
  emit(time,
       detached                    ? MissionEventKind::kDetached
       : record.type == "attached" ? MissionEventKind::kAttached
                                   : MissionEventKind::kInfo,
       text.str());
  summary_.magnet_events.push_back(std::move(record));
}

void MissionMonitor::recordHealthEvent(double time, std::string_view device, bool latches,
                                       mission::HealthChange change, drivers::DeviceState state,
                                       std::string_view reason, double last_feedback) {
  // A latched fault stays open until the mission clears it; a watched-only
  // one until the device reports ok again.
  const auto open = [&]() -> FaultRecord* {
    for (auto it = summary_.faults.rbegin(); it != summary_.faults.rend(); ++it) {
      if (it->device == device && (it->latched ? it->cleared < 0.0 : it->recovered < 0.0)) {
        return &*it;
      }
    }
    return nullptr;
  };
  const std::string name(device);
  switch (change) {
    case mission::HealthChange::kLatched:
      summary_.faults.push_back(
          {name, std::string(reason), time, phase_, -1.0, -1.0, true, last_feedback});
      emit(time, MissionEventKind::kError,
           "device fault latched: " + name + ": " + std::string(reason));
      break;
    case mission::HealthChange::kReported: {
      FaultRecord* fault = open();
      if (!latches && state == drivers::DeviceState::kFault && fault == nullptr) {
        summary_.faults.push_back(
            {name, std::string(reason), time, phase_, -1.0, -1.0, false, last_feedback});
        emit(time, MissionEventKind::kWarning,
             "device fault (watched, not latched): " + name + ": " + std::string(reason));
      } else if (fault != nullptr && state == drivers::DeviceState::kOk && fault->recovered < 0.0) {
        fault->recovered = time;
        emit(time, MissionEventKind::kWarning,
             "device " + name + " reports ok again" +
                 (fault->latched ? "; its fault stays latched" : ""));
      }
      break;
    }
    case mission::HealthChange::kCleared:
      if (FaultRecord* fault = open(); fault != nullptr) {
        fault->cleared = time;
      }
      emit(time, MissionEventKind::kInfo, "device " + name + ": fault cleared by the mission");
      break;
  }
}

void MissionMonitor::addError(std::string message) {
  emit(last_time_, MissionEventKind::kError, message);
  summary_.errors.push_back(std::move(message));
}

void MissionMonitor::statusChanged(const bt::StatusChange& event) noexcept {
  if (event.node == nullptr || event.halted) {
    return;
  }
  const std::string& type = event.node->type();
  try {
    // The recovery's own failures (a refused withdrawal, say) are not why it
    // started: the phase's failing leaf is, even in the same tree tick.
    if (event.current == bt::Status::Failure && event.node->childCount() == 0 &&
        event.node->path().find("/Abort/") == std::string::npos) {
      last_failed_leaf_ = event.node->path();
      last_failure_time_ = event.time;
    }
    if (type == "GoToCompliantPose" && probe_point_ > 0) {
      if (event.current == bt::Status::Success) {
        ProbePointRecord& record = point(probe_point_);
        if (!record.probed) {
          record.probed = true;
          record.probed_time = event.time;
          emit(event.time, MissionEventKind::kPointProbed,
               "probe point " + std::to_string(probe_point_) + " probed");
        }
      } else if (event.current == bt::Status::Failure) {
        emit(event.time, MissionEventKind::kRetry,
             "touch of probe point " + std::to_string(probe_point_) + " failed");
      }
    } else if (type == "RecordCpReading" && event.current == bt::Status::Failure &&
               probe_point_ > 0) {
      emit(event.time, MissionEventKind::kRetry,
           "CP reading at probe point " + std::to_string(probe_point_) + " failed");
    } else if (type == "MagnetContactDetected" && event.current == bt::Status::Success) {
      emit(event.time, MissionEventKind::kContactDetected, "magnet contact detected");
    } else if (event.current == bt::Status::Failure &&
               event.node->path().find("/release_magnet/") != std::string::npos &&
               event.node->kind() == bt::NodeKind::Action) {
      // An attempt to release the magnet failed (the piston's device not ok,
      // or the piston not back in time): reported, never hidden. A
      // condition failing (MagnetAttached: nothing holds) is no attempt.
      ++release_attempts_failed_;
      summary_.faults.push_back({"magnet_release",
                                 "attempt " + std::to_string(release_attempts_failed_) + ": " +
                                     event.node->path() + " failed",
                                 event.time, phase_, -1.0, -1.0});
      emit(event.time, MissionEventKind::kError,
           "magnet release attempt " + std::to_string(release_attempts_failed_) + " failed");
    } else if (type == "IsAttached" && event.current == bt::Status::Failure) {
      emit(event.time, MissionEventKind::kWarning, "the vehicle is no longer attached");
    }
  } catch (...) {
    // Bookkeeping must not break the tree's tick: a failed allocation here
    // loses a progress line, never the mission.
  }
}

void MissionMonitor::runtimeError(const bt::RuntimeErrorEvent& event) noexcept {
  try {
    const std::string where = event.node != nullptr ? event.node->path() + ": " : "";
    summary_.errors.push_back(where + std::string(event.message));
  } catch (...) {
    // As in statusChanged: losing a message must not stop the tree.
  }
}

MissionSummary& MissionMonitor::finish(double time) {
  if (touching_) {
    closeTouch();
  }
  if (!summary_.phases.empty()) {
    summary_.phases.back().duration = time - summary_.phases.back().start;
  }
  summary_.mission_time = time;
  return summary_;
}

}  // namespace uvms::apps
