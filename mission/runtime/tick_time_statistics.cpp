#include "mission/runtime/tick_time_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace uvms::mission {

TickTimeStatistics::TickTimeStatistics(std::size_t capacity) : capacity_(capacity) {
  samples_.reserve(capacity);
}

void TickTimeStatistics::record(double seconds) noexcept {
  max_ = std::max(max_, seconds);
  ++count_;
  if (samples_.size() < capacity_) {
    samples_.push_back(seconds);
  }
}

TickTimeSummary TickTimeStatistics::summarize() const {
  TickTimeSummary summary;
  summary.ticks = count_;
  summary.max = max_;
  if (samples_.empty()) {
    return summary;
  }
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = [&](double fraction) {
    const auto index =
        static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size())));
    return sorted[std::min(sorted.size(), std::max<std::size_t>(index, 1)) - 1];
  };
  summary.median = rank(0.5);
  summary.p99 = rank(0.99);
  return summary;
}

}  // namespace uvms::mission
