#pragma once

// A bounded multi-producer queue that never blocks and never allocates after
// construction: producers (the control tick, the BT, a worker thread)
// either claim a slot with one compare-and-swap or are told the queue is full.
// This is D. Vyukov's bounded MPMC queue (each cell carries a sequence number
// that says whether it is free for the producer or full for the consumer of a
// given lap), used with one consumer (the telemetry worker; the vision worker).

#include <atomic>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <type_traits>

namespace uvms {

/// Fixed-capacity lock-free queue of T; capacity is a power of two.
template <typename T>
class BoundedQueue {
  static_assert(std::is_nothrow_copy_assignable_v<T>, "queued values are copied in noexcept code");

 public:
  /// Allocates every cell now; `capacity` must be a power of two >= 2.
  explicit BoundedQueue(std::size_t capacity)
      : cells_(checkedCapacity(capacity) ? std::make_unique<Cell[]>(capacity) : nullptr),
        mask_(capacity - 1) {
    for (std::size_t i = 0; i < capacity; ++i) {
      cells_[i].sequence.store(i, std::memory_order_relaxed);
    }
  }

  BoundedQueue(const BoundedQueue&) = delete;
  BoundedQueue& operator=(const BoundedQueue&) = delete;

  std::size_t capacity() const noexcept { return mask_ + 1; }
  /// How many values are queued, as of a moment during the call (the
  /// producers and the consumer may move on at once): for pacing, not for
  /// deciding whether a push will succeed.
  std::size_t sizeApprox() const noexcept {
    const std::size_t dequeued = dequeue_pos_.load(std::memory_order_relaxed);
    const std::size_t enqueued = enqueue_pos_.load(std::memory_order_relaxed);
    return enqueued > dequeued ? enqueued - dequeued : 0;
  }

  /// Copies `value` in; false when the queue is full (nothing is waited for).
  bool tryPush(const T& value) noexcept {
    std::size_t pos = enqueue_pos_.load(std::memory_order_relaxed);
    for (;;) {
      Cell& cell = cells_[pos & mask_];
      const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
      const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
      if (diff == 0) {
        if (enqueue_pos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
          cell.value = value;
          cell.sequence.store(pos + 1, std::memory_order_release);
          return true;
        }
      } else if (diff < 0) {
        return false;
      } else {
        pos = enqueue_pos_.load(std::memory_order_relaxed);
      }
    }
  }

  /// Copies the oldest value out into `value`; false when the queue is empty.
  bool tryPop(T& value) noexcept {
    std::size_t pos = dequeue_pos_.load(std::memory_order_relaxed);
    for (;;) {
      Cell& cell = cells_[pos & mask_];
      const std::size_t seq = cell.sequence.load(std::memory_order_acquire);
      const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos + 1);
      if (diff == 0) {
        if (dequeue_pos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) {
          value = cell.value;
          cell.sequence.store(pos + mask_ + 1, std::memory_order_release);
          return true;
        }
      } else if (diff < 0) {
        return false;
      } else {
        pos = dequeue_pos_.load(std::memory_order_relaxed);
      }
    }
  }

 private:
  struct Cell {
    std::atomic<std::size_t> sequence{0};
    T value{};
  };

  static bool checkedCapacity(std::size_t capacity) {
    if (capacity < 2 || (capacity & (capacity - 1)) != 0) {
      throw std::invalid_argument("BoundedQueue capacity must be a power of two >= 2");
    }
    return true;
  }

  std::unique_ptr<Cell[]> cells_;
  std::size_t mask_;
  // Producers and the consumer touch different cache lines.
  alignas(64) std::atomic<std::size_t> enqueue_pos_{0};
  alignas(64) std::atomic<std::size_t> dequeue_pos_{0};
};

}  // namespace uvms
