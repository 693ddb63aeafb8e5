#include "libuvms/common/bounded_queue.hpp"

#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms {
namespace {

TEST(BoundedQueue, RejectsCapacitiesThatAreNotPowersOfTwo) {
  EXPECT_THROW(BoundedQueue<int>(0), std::invalid_argument);
  EXPECT_THROW(BoundedQueue<int>(1), std::invalid_argument);
  EXPECT_THROW(BoundedQueue<int>(6), std::invalid_argument);
  EXPECT_EQ(BoundedQueue<int>(8).capacity(), 8u);
}

TEST(BoundedQueue, IsFirstInFirstOutAndRefusesWhenFull) {
  BoundedQueue<int> queue(4);
  EXPECT_EQ(queue.sizeApprox(), 0u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(queue.tryPush(i));
  }
  EXPECT_EQ(queue.sizeApprox(), 4u);
  EXPECT_FALSE(queue.tryPush(99));
  int value = -1;
  EXPECT_TRUE(queue.tryPop(value));
  EXPECT_EQ(value, 0);
  EXPECT_EQ(queue.sizeApprox(), 3u);
  // One slot is free again, and it is reused after the wrap-around.
  EXPECT_TRUE(queue.tryPush(4));
  EXPECT_FALSE(queue.tryPush(5));
  for (int expected = 1; expected <= 4; ++expected) {
    ASSERT_TRUE(queue.tryPop(value));
    EXPECT_EQ(value, expected);
  }
  EXPECT_FALSE(queue.tryPop(value));
}

TEST(BoundedQueue, PushAndPopDoNotAllocate) {
  BoundedQueue<double> queue(16);
  double out = 0.0;
  testing::AllocationCounter allocations;
  for (int lap = 0; lap < 10; ++lap) {
    for (int i = 0; i < 20; ++i) {
      queue.tryPush(i);
    }
    while (queue.tryPop(out)) {
    }
  }
  EXPECT_EQ(allocations.count(), 0u);
}

// Four producers push their own increasing sequences concurrently with one
// consumer: every accepted value arrives exactly once and each producer's
// values arrive in the order it pushed them.
TEST(BoundedQueue, ManyProducersOneConsumerLoseNothingAccepted) {
  constexpr int kProducers = 4;
  constexpr std::uint32_t kPerProducer = 20000;
  BoundedQueue<std::uint64_t> queue(64);
  std::vector<std::uint64_t> accepted(kProducers, 0);
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p) {
    producers.emplace_back([&queue, &accepted, p] {
      for (std::uint32_t i = 0; i < kPerProducer; ++i) {
        const std::uint64_t value = (static_cast<std::uint64_t>(p) << 32) | i;
        while (!queue.tryPush(value)) {
          std::this_thread::yield();
        }
        ++accepted[static_cast<std::size_t>(p)];
      }
    });
  }
  std::vector<std::int64_t> last(kProducers, -1);
  std::uint64_t received = 0;
  const std::uint64_t expected = kProducers * static_cast<std::uint64_t>(kPerProducer);
  std::uint64_t value = 0;
  while (received < expected) {
    if (!queue.tryPop(value)) {
      std::this_thread::yield();
      continue;
    }
    const auto producer = static_cast<std::size_t>(value >> 32);
    const auto index = static_cast<std::int64_t>(value & 0xffffffffu);
    ASSERT_LT(producer, static_cast<std::size_t>(kProducers));
    ASSERT_EQ(index, last[producer] + 1) << "producer " << producer << " out of order";
    last[producer] = index;
    ++received;
  }
  for (auto& thread : producers) {
    thread.join();
  }
  EXPECT_FALSE(queue.tryPop(value));
  for (int p = 0; p < kProducers; ++p) {
    EXPECT_EQ(accepted[static_cast<std::size_t>(p)], kPerProducer);
    EXPECT_EQ(last[static_cast<std::size_t>(p)], static_cast<std::int64_t>(kPerProducer) - 1);
  }
}

}  // namespace
}  // namespace uvms
