#include "drivers/sim/emulators/fault_schedule.hpp"

#include <algorithm>
#include <string>

namespace uvms::drivers::emulators {
namespace {

FaultKind parseKind(const ConfigNode& node) {
  const auto name = node.get<std::string>("fault");
  if (name == "silent") {
    return FaultKind::kSilent;
  }
  if (name == "late") {
    return FaultKind::kLate;
  }
  if (name == "corrupt") {
    return FaultKind::kCorrupt;
  }
  if (name == "fault") {
    return FaultKind::kDeviceFault;
  }
  if (name == "clear") {
    return FaultKind::kClear;
  }
  node["fault"].fail("expected silent, late, corrupt, fault or clear, got '" + name + "'");
}

}  // namespace

FaultSchedule::FaultSchedule(const ConfigNode& root, const FaultTargets& targets) {
  root.expectOnly({"faults"});
  std::vector<Change> changes;
  for (const ConfigNode& entry : root["faults"].elements()) {
    entry.expectOnly({"at", "target", "fault", "delay", "duration"});
    Change change;
    change.at = entry.getInRange("at", 0.0, 1e7);
    const auto target = entry.get<std::string>("target");
    const auto it = targets.find(target);
    if (it == targets.end()) {
      std::string known;
      for (const auto& [name, devices] : targets) {
        known += (known.empty() ? "" : ", ") + name;
      }
      entry["target"].fail("no emulated device or bus '" + target + "' (known: " + known + ")");
    }
    change.devices = &it->second;
    change.kind = parseKind(entry);
    if (change.kind == FaultKind::kDeviceFault) {
      for (const EmulatedDevice* device : it->second) {
        if (!device->reportsFaults()) {
          entry["fault"].fail("'" + std::string(device->name()) +
                              "' has no fault report on its wire (silent, late, corrupt apply)");
        }
      }
    }
    if (change.kind == FaultKind::kLate) {
      change.delay = entry.getInRange("delay", 1e-3, 60.0);
    } else if (entry.has("delay")) {
      entry["delay"].fail("only for fault: late");
    }
    changes.push_back(change);
    if (entry.has("duration")) {
      if (change.kind == FaultKind::kClear) {
        entry["duration"].fail("a clear has no duration");
      }
      Change end = change;
      end.at = change.at + entry.getInRange("duration", 1e-3, 1e7);
      end.on = false;
      changes.push_back(end);
    }
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const Change& a, const Change& b) { return a.at < b.at; });
  changes_ = std::move(changes);
}

void FaultSchedule::update(double now) noexcept {
  while (next_ < changes_.size() && changes_[next_].at <= now) {
    const Change& change = changes_[next_++];
    for (EmulatedDevice* device : *change.devices) {
      setFault(device->faults(), change.kind, change.on, change.delay);
    }
  }
}

}  // namespace uvms::drivers::emulators
