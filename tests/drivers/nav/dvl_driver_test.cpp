#include "drivers/nav/dvl_driver.hpp"

#include <gtest/gtest.h>

#include "tests/drivers/nav/pd0_test_ensemble.hpp"
#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

DvlDriverConfig config(NavFormat format) {
  DvlDriverConfig c;
  c.link.format = format;
  c.link.latency = 0.05;
  c.beam_angle_deg = 25.0;
  return c;
}

TEST(DvlDriver, TurnsEnsemblesIntoStampedSamples) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(100.0);
  DvlDriver driver(transport, clock, config(NavFormat::kPd0));
  AidingQueue queue;
  pipe.push(testing::encoded(testing::testEnsemble()));
  driver.poll(queue);
  ASSERT_EQ(queue.size(), 1u);
  const auto& s = std::get<navigation::DvlSample>(queue[0]);
  EXPECT_DOUBLE_EQ(s.stamp, 100.0 - 0.05);
  EXPECT_TRUE(s.bottom_lock);
  EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector3d(0.512, -0.256, 0.010)));
  EXPECT_NEAR(s.altitude, (12.34 + 12.40 + 12.50 + 700.0) / 4.0, 1e-12);
  EXPECT_EQ(driver.stats().beam_angle_mismatch, 0u);
}

TEST(DvlDriver, ReportsLostBottomAndRefusesEarthCoordinates) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(0.0);
  DvlDriver driver(transport, clock, config(NavFormat::kPd0));
  AidingQueue queue;
  Pd0Ensemble lost = testing::testEnsemble();
  lost.bottom.valid = {false, false, false, false};
  lost.bottom.range = {0, 0, 0, 0};
  Pd0Ensemble earth = testing::testEnsemble();
  earth.fixed.coordinate_transform = 0x1F;
  Pd0Ensemble other_angle = testing::testEnsemble();
  other_angle.fixed.beam_angle_deg = 30.0;
  pipe.push(testing::encoded(lost));
  pipe.push(testing::encoded(earth));
  pipe.push(testing::encoded(other_angle));
  driver.poll(queue);
  ASSERT_EQ(queue.size(), 2u);
  EXPECT_FALSE(std::get<navigation::DvlSample>(queue[0]).bottom_lock);
  EXPECT_EQ(driver.stats().unsupported_coordinates, 1u);
  EXPECT_EQ(driver.stats().beam_angle_mismatch, 1u);
}

TEST(DvlDriver, ReadsPd6BottomTrack) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(5.0);
  DvlDriver driver(transport, clock, config(NavFormat::kPd6));
  AidingQueue queue;
  const std::string text =
      ":BD,+0.00,+0.00,+0.00,  8.50,  0.00\r\n:BI,  +100,  -200,   +30,    +1,A\r\n";
  pipe.push(std::vector<std::uint8_t>(text.begin(), text.end()));
  driver.poll(queue);
  ASSERT_EQ(queue.size(), 1u);
  const auto& s = std::get<navigation::DvlSample>(queue[0]);
  EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector3d(0.1, -0.2, 0.03)));
  EXPECT_DOUBLE_EQ(s.altitude, 8.5);
  EXPECT_DOUBLE_EQ(s.stamp, 4.95);
}

TEST(DvlDriver, PollAllocatesNothing) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(0.0);
  DvlDriver driver(transport, clock, config(NavFormat::kPd0));
  AidingQueue queue;
  for (int i = 0; i < 5; ++i)
    pipe.push(testing::encoded(testing::testEnsemble()));
  const ::uvms::testing::AllocationCounter counter;
  driver.poll(queue);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(queue.size(), 5u);
}

}  // namespace
}  // namespace uvms::drivers
