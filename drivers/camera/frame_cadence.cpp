#include "drivers/camera/frame_cadence.hpp"

#include <cmath>

namespace uvms::drivers {

void FrameCadence::onFrame(double arrival, CameraStatistics& statistics) noexcept {
  ++statistics.frames;
  if (started_) {
    const double periods = (arrival - last_arrival_) / period_;
    if (periods > 1.5) {
      ++statistics.late_frames;
      statistics.dropped_frames += static_cast<std::uint64_t>(std::lround(periods)) - 1;
    }
  }
  last_arrival_ = arrival;
  started_ = true;
}

}  // namespace uvms::drivers
