#include "apps/uvms_mission/link_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace uvms::apps {

LinkMonitor::LinkMonitor(std::vector<Source> sources, double max_gap) {
  if (!(max_gap > 0.0) || !std::isfinite(max_gap)) {
    throw std::invalid_argument("LinkMonitor: max_gap must be positive and finite");
  }
  const auto bins = static_cast<std::size_t>(std::ceil(max_gap / bin_)) + 1;
  for (Source& source : sources) {
    if ((source.device == nullptr) == (source.delivered == nullptr)) {
      throw std::invalid_argument("LinkMonitor: link '" + source.name +
                                  "' needs exactly one of a device and a counter");
    }
    Link link;
    link.source = std::move(source);
    link.histogram.assign(bins, 0);
    links_.push_back(std::move(link));
  }
}

void LinkMonitor::afterControlTick(double now) {
  for (Link& link : links_) {
    bool updated = false;
    if (link.source.device != nullptr) {
      const double feedback = link.source.device->health().last_feedback;
      updated = feedback >= 0.0 && feedback != link.last_feedback;
      link.last_feedback = feedback;
    } else {
      const std::uint64_t count = *link.source.delivered;
      updated = count != link.last_count;
      link.last_count = count;
    }
    if (!updated) {
      continue;
    }
    if (link.last_update >= 0.0) {
      const double gap = now - link.last_update;
      link.max_gap = std::max(link.max_gap, gap);
      const auto bin = std::min(static_cast<std::size_t>(std::max(0.0, std::round(gap / bin_))),
                                link.histogram.size() - 1);
      ++link.histogram[bin];
    }
    link.last_update = now;
    ++link.updates;
  }
}

void LinkMonitor::fill(std::size_t i, LinkRecord& record) const {
  const Link& link = links_.at(i);
  record.feedback_updates = link.updates;
  record.max_gap = link.max_gap;
  long gaps = 0;
  for (const long n : link.histogram) {
    gaps += n;
  }
  record.median_gap = 0.0;
  record.late = 0;
  if (gaps == 0) {
    return;
  }
  long below = 0;
  std::size_t median = 0;
  for (; median < link.histogram.size(); ++median) {
    below += link.histogram[median];
    if (2 * below >= gaps) {
      break;
    }
  }
  record.median_gap = static_cast<double>(median) * bin_;
  for (std::size_t b = 2 * median + 1; b < link.histogram.size(); ++b) {
    record.late += link.histogram[b];
  }
}

}  // namespace uvms::apps
