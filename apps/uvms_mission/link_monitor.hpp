#pragma once

// How regularly each device's feedback reached the control tick over a run
// of the vehicle mode: a loop observer that notes, every control tick, which
// links delivered something new, and keeps the gaps between deliveries in a
// histogram of 1 ms bins (fixed at construction, so the tick does not
// allocate). A gap longer than twice the link's median gap is "late": at
// least one expected sample missing or delayed. The median comes from the
// run itself because the links' nominal rates differ (100 Hz PDOs and
// heartbeats, 8 Hz DVL, 1 Hz GPS) and the drivers do not all know theirs.

#include <cstdint>
#include <string>
#include <vector>

#include "apps/uvms_mission/mission_summary.hpp"
#include "drivers/interfaces/device.hpp"
#include "mission/runtime/mission_loop.hpp"

namespace uvms::apps {

/// Feedback-gap statistics per link.
class LinkMonitor final : public mission::LoopObserver {
 public:
  /// What the monitor watches of one link: a device's last-feedback time,
  /// or a counter of delivered samples (a navigation stream). Outlives the
  /// monitor.
  struct Source {
    std::string name;
    const drivers::Device* device = nullptr;
    const std::uint64_t* delivered = nullptr;  ///< used when device is null
  };
  /// Gaps up to `max_gap` [s] are binned at 1 ms; longer ones count in the
  /// last bin (and in the maximum exactly).
  explicit LinkMonitor(std::vector<Source> sources, double max_gap = 2.0);

  void afterControlTick(double now) override;
  void afterTreeTick(double) override {}

  /// The statistics of link `i` (in the constructor's order) into `record`.
  void fill(std::size_t i, LinkRecord& record) const;
  std::size_t size() const noexcept { return links_.size(); }

 private:
  struct Link {
    Source source;
    double last_feedback = -1.0;
    std::uint64_t last_count = 0;
    double last_update = -1.0;
    long updates = 0;
    double max_gap = 0.0;
    std::vector<long> histogram;
  };
  std::vector<Link> links_;
  double bin_ = 1e-3;
};

}  // namespace uvms::apps
