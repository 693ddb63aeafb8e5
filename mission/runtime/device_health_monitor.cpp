#include "mission/runtime/device_health_monitor.hpp"

#include <stdexcept>

namespace uvms::mission {

const char* toString(HealthChange change) noexcept {
  switch (change) {
    case HealthChange::kReported:
      return "reported";
    case HealthChange::kLatched:
      return "latched";
    case HealthChange::kCleared:
      return "cleared";
  }
  return "unknown";
}

DeviceHealthMonitor::DeviceHealthMonitor(const std::vector<const drivers::Device*>& latching,
                                         const std::vector<const drivers::Device*>& watched_only,
                                         std::size_t event_capacity)
    : ring_(event_capacity) {
  if (event_capacity == 0) {
    throw std::invalid_argument("DeviceHealthMonitor: the event capacity must be positive");
  }
  const auto watch = [this](const drivers::Device* device, bool latches) {
    if (device == nullptr) {
      throw std::invalid_argument("DeviceHealthMonitor: a device is missing (null)");
    }
    Watched watched;
    watched.device = device;
    watched.latches = latches;
    devices_.push_back(watched);
  };
  for (const drivers::Device* device : latching) {
    watch(device, true);
  }
  for (const drivers::Device* device : watched_only) {
    watch(device, false);
  }
}

void DeviceHealthMonitor::emit(double time, int device, HealthChange change,
                               const char* reason) noexcept {
  const Watched& watched = devices_[static_cast<std::size_t>(device)];
  ring_[static_cast<std::size_t>(count_) % ring_.size()] = {
      time, device, change, watched.reported, reason, watched.latched, watched.last_feedback};
  ++count_;
}

const HealthEvent* DeviceHealthMonitor::event(long sequence) const noexcept {
  const long kept = static_cast<long>(ring_.size());
  if (sequence < 0 || sequence >= count_ || sequence < count_ - kept) {
    return nullptr;
  }
  return &ring_[static_cast<std::size_t>(sequence) % ring_.size()];
}

void DeviceHealthMonitor::update(double now) noexcept {
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    Watched& watched = devices_[i];
    const drivers::DeviceHealth health = watched.device->health();
    watched.last_feedback = health.last_feedback;
    const int index = static_cast<int>(i);
    if (!watched.seen || health.state != watched.reported) {
      watched.seen = true;
      watched.reported = health.state;
      emit(now, index, HealthChange::kReported, health.reason);
    }
    if (armed_ && watched.latches && !watched.latched &&
        health.state == drivers::DeviceState::kFault) {
      watched.latched = true;
      watched.latched_reason = health.reason;
      watched.latched_since = now;
      emit(now, index, HealthChange::kLatched, health.reason);
    }
  }
}

int DeviceHealthMonitor::find(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (name == devices_[i].device->name()) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

const char* DeviceHealthMonitor::name(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].device->name();
}

bool DeviceHealthMonitor::latched(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].latched;
}

bool DeviceHealthMonitor::latches(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].latches;
}

const char* DeviceHealthMonitor::latchedReason(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].latched_reason;
}

double DeviceHealthMonitor::latchedSince(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].latched_since;
}

drivers::DeviceState DeviceHealthMonitor::reported(int device) const noexcept {
  return devices_[static_cast<std::size_t>(device)].reported;
}

int DeviceHealthMonitor::firstLatched() const noexcept {
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    if (devices_[i].latched) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool DeviceHealthMonitor::clear(int device, double now) noexcept {
  Watched& watched = devices_[static_cast<std::size_t>(device)];
  if (!watched.latched) {
    return true;
  }
  if (watched.reported != drivers::DeviceState::kOk) {
    return false;
  }
  watched.latched = false;
  watched.latched_reason = "";
  watched.latched_since = -1.0;
  emit(now, device, HealthChange::kCleared, "cleared by the mission");
  return true;
}

}  // namespace uvms::mission
