#pragma once

// The samples the navigation drivers produced since the control tick last
// drained them: a fixed-capacity buffer the tick hands to the filter as
// NavigationInput::aiding, then clears. The simulator fills the same queue.

#include <array>
#include <cstddef>
#include <cstdint>

#include "libuvms/navigation/navigation_samples.hpp"

namespace uvms::drivers {

/// Fixed-capacity queue of aiding samples; push() never allocates.
class AidingQueue {
 public:
  static constexpr std::size_t kCapacity = 32;

  /// Appends; false (and counted) when full.
  bool push(const navigation::AidingSample& sample) noexcept {
    if (size_ == kCapacity) {
      ++dropped_;
      return false;
    }
    items_[size_++] = sample;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  const navigation::AidingSample* data() const noexcept { return items_.data(); }
  std::size_t size() const noexcept { return size_; }
  const navigation::AidingSample& operator[](std::size_t i) const noexcept { return items_[i]; }
  /// Samples refused because the queue was full, since construction.
  std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::array<navigation::AidingSample, kCapacity> items_{};
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace uvms::drivers
