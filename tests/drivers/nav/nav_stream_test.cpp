#include "drivers/nav/nav_stream.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uvms::drivers {
namespace {

TEST(NavStream, NamesAreTheSensorsKeys) {
  for (const char* name : {"imu", "dvl", "ahrs", "gps", "depth"}) {
    NavStream stream{};
    ASSERT_TRUE(parseNavStream(name, stream)) << name;
    EXPECT_EQ(std::string(navStreamName(stream)), name);
  }
  NavStream stream = NavStream::kGps;
  EXPECT_FALSE(parseNavStream("ins", stream));
  EXPECT_FALSE(parseNavStream("IMU", stream));
  EXPECT_FALSE(parseNavStream("", stream));
  EXPECT_EQ(stream, NavStream::kGps);
  EXPECT_EQ(std::string(navStreamName(NavStream::kCount)), "unknown");
}

}  // namespace
}  // namespace uvms::drivers
