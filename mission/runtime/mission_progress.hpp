#pragma once

// Where the mission stands, as its tree reports it (SetPhase, PopSetpoint):
// the current phase and probe point, for the progress display, the summary
// and telemetry. The control stack knows nothing of it.

#include <string>
#include <string_view>

#include "mission/nodes/robot.hpp"

namespace uvms::mission {

/// The mission's bookkeeping, kept by the mission loop's owner.
class MissionProgress final : public MissionBookkeeping {
 public:
  void reportPhase(std::string_view phase) override { phase_ = phase; }
  void reportProbePoint(int index) override { probe_point_ = index; }

  /// Empty until the tree sets the first phase.
  const std::string& phase() const noexcept { return phase_; }
  /// 1-based; 0 before the first point.
  int probePoint() const noexcept { return probe_point_; }

 private:
  std::string phase_;
  int probe_point_ = 0;
};

}  // namespace uvms::mission
