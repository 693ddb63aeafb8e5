#pragma once

// CPU time per control tick over a whole run: median, 99th percentile and
// maximum. Samples go into storage reserved at construction (the control
// thread records one per tick without allocating); the order statistics are
// computed once, at the end.

#include <cstddef>
#include <vector>

namespace uvms::mission {

/// Order statistics of the recorded tick times [s].
struct TickTimeSummary {
  std::size_t ticks = 0;  ///< samples the figures are computed from
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// Per-tick CPU times of a run.
class TickTimeStatistics {
 public:
  /// Room for `capacity` samples; later samples count towards max only.
  explicit TickTimeStatistics(std::size_t capacity);

  /// One tick's time [s]. Allocation-free.
  void record(double seconds) noexcept;
  /// Median, 99th percentile (nearest rank) and maximum of the samples.
  [[nodiscard]] TickTimeSummary summarize() const;

 private:
  std::vector<double> samples_;
  std::size_t capacity_;
  double max_ = 0.0;
  std::size_t count_ = 0;
};

}  // namespace uvms::mission
