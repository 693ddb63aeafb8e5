#pragma once

// The samples the navigation sensors delivered since the control tick last
// drained them: a fixed-capacity buffer the tick hands to the filter, then
// clears. One for the IMU samples (oldest first) and one for the aiding
// samples (aiding_queue.hpp, imu_queue.hpp).

#include <array>
#include <cstddef>
#include <cstdint>

namespace uvms::drivers {

/// Fixed-capacity queue of `Capacity` samples; push() never allocates.
template <class Sample, std::size_t Capacity>
class SampleQueue {
 public:
  static constexpr std::size_t kCapacity = Capacity;

  /// Appends; false (and counted) when full.
  bool push(const Sample& sample) noexcept {
    if (size_ == kCapacity) {
      ++dropped_;
      return false;
    }
    items_[size_++] = sample;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  const Sample* data() const noexcept { return items_.data(); }
  std::size_t size() const noexcept { return size_; }
  const Sample& operator[](std::size_t i) const noexcept { return items_[i]; }
  /// Samples refused because the queue was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::array<Sample, kCapacity> items_{};
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace uvms::drivers
