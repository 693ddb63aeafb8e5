#pragma once

// The IMU samples the navigation sensors delivered since the control tick
// last drained them, oldest first: a fixed-capacity buffer beside the
// AidingQueue. At the Girona1000's rates one IMU sample arrives per 10 ms
// tick; a late serial burst can bring a few at once, and each drives one
// filter prediction.

#include <array>
#include <cstddef>
#include <cstdint>

#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// Fixed-capacity queue of IMU samples; push() never allocates.
class ImuQueue {
 public:
  static constexpr std::size_t kCapacity = 16;

  /// Appends; false (and counted) when full.
  bool push(const navigation::ImuSample& sample) noexcept {
    if (size_ == kCapacity) {
      ++dropped_;
      return false;
    }
    items_[size_++] = sample;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  std::size_t size() const noexcept { return size_; }
  const navigation::ImuSample& operator[](std::size_t i) const noexcept { return items_[i]; }
  /// Samples refused because the queue was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::array<navigation::ImuSample, kCapacity> items_{};
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace uvms::drivers
