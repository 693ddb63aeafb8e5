#include "drivers/nav/ins_nmea_driver.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "tests/drivers/serial/memory_transport.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

std::vector<std::uint8_t> bytes(const std::string& body) {
  char tail[8];
  std::snprintf(tail, sizeof(tail), "*%02X\r\n", nmeaChecksum(body));
  const std::string s = "$" + body + tail;
  return {s.begin(), s.end()};
}

TEST(InsNmeaDriver, TakesTheInsSolutionAsIs) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(10.0);
  NmeaDriverConfig c;
  c.origin_latitude = 41.0;
  c.origin_longitude = 2.0;
  c.link.latency = 0.02;
  c.timeout = 1.0;
  InsNmeaDriver ins(transport, clock, c);
  EXPECT_FALSE(ins.estimate().status.valid);
  pipe.push(bytes("INGGA,093015.00,4100.0000,N,00200.0000,E,1,10,0.8,-12.50,M,,M,,"));
  pipe.push(bytes("INRMC,093015.00,A,4100.0000,N,00200.0000,E,2.000,90.00,171226,,,A"));
  pipe.push(bytes("PSXN,24,0.00,0.00,5.73,0.10"));
  pipe.push(bytes("PSXN,23,0.00,0.00,90.00,0.00"));  // the example's layout (pynmea2 sxn.py)
  ins.poll();
  const auto& e = ins.estimate();
  EXPECT_TRUE(e.status.valid);
  EXPECT_DOUBLE_EQ(e.stamp, 9.98);
  EXPECT_NEAR(e.state.position.norm() - 12.5, 0.0, 1e-6);          // at the origin, 12.5 m down
  EXPECT_NEAR(e.state.velocity.y(), 2.0 * 1852.0 / 3600.0, 1e-9);  // 2 kn east
  EXPECT_NEAR(e.state.velocity.x(), 0.0, 1e-9);
  EXPECT_NEAR(e.state.velocity.z(), 0.10, 1e-12);
  // Heading east: the body's x is east, so the body velocity is forward.
  EXPECT_NEAR(e.linear_velocity.x(), 2.0 * 1852.0 / 3600.0, 1e-9);
  EXPECT_NEAR(e.angular_velocity.z(), 5.73 * M_PI / 180.0, 1e-12);
}

TEST(InsNmeaDriver, StalePartsInvalidateTheSolution) {
  testing::MemoryPipe pipe;
  testing::MemoryTransport transport(pipe);
  ManualClock clock(0.0);
  NmeaDriverConfig c;
  c.timeout = 0.5;
  InsNmeaDriver ins(transport, clock, c);
  pipe.push(bytes("INGGA,093015.00,0000.0000,N,00000.0000,E,1,10,0.8,0.0,M,,M,,"));
  pipe.push(bytes("INRMC,093015.00,A,0000.0000,N,00000.0000,E,0.0,0.0,171226,,,A"));
  pipe.push(bytes("PSXN,24,0.00,0.00,0.00,0.00"));
  pipe.push(bytes("PASHR,093015.000,10.0,T,0.0,0.0,0.0,0.0,0.0,0.0,1,1"));
  ins.poll();
  EXPECT_TRUE(ins.estimate().status.valid);
  clock.advance(1.0);
  pipe.push(bytes("PASHR,093016.000,10.0,T,0.0,0.0,0.0,0.0,0.0,0.0,1,1"));
  pipe.push(bytes("PSXN,23,abc,0.00,90.00,0.00"));
  const ::uvms::testing::AllocationCounter counter;
  ins.poll();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_FALSE(ins.estimate().status.valid);
  EXPECT_TRUE(ins.estimate().status.missing[static_cast<int>(navigation::Aiding::kPosition)]);
  EXPECT_EQ(ins.malformed(), 1u);
}

}  // namespace
}  // namespace uvms::drivers
