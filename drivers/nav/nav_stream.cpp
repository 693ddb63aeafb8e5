#include "drivers/nav/nav_stream.hpp"

#include <array>

namespace uvms::drivers {

namespace {
constexpr std::array<const char*, kNavStreamCount> kNames{"imu", "dvl", "ahrs", "gps", "depth"};
}  // namespace

const char* navStreamName(NavStream stream) noexcept {
  const int i = static_cast<int>(stream);
  return i >= 0 && i < kNavStreamCount ? kNames[i] : "unknown";
}

bool parseNavStream(std::string_view name, NavStream& stream) noexcept {
  for (int i = 0; i < kNavStreamCount; ++i) {
    if (name == kNames[i]) {
      stream = static_cast<NavStream>(i);
      return true;
    }
  }
  return false;
}

}  // namespace uvms::drivers
