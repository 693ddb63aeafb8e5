#pragma once

// The navigation sensors' byte streams by name, as navigation recordings
// (nav_recording.hpp) label their records and NavSensorSuite routes them:
// "imu", "dvl", "ahrs", "gps", "depth" — the keys of the `sensors:` map.

#include <string_view>

namespace uvms::drivers {

/// One sensor's stream.
enum class NavStream : int { kImu = 0, kDvl, kAhrs, kGps, kDepth, kCount };
inline constexpr int kNavStreamCount = static_cast<int>(NavStream::kCount);

/// "imu", "dvl", "ahrs", "gps", "depth".
const char* navStreamName(NavStream stream) noexcept;
/// The stream named `name`; false for any other text.
[[nodiscard]] bool parseNavStream(std::string_view name, NavStream& stream) noexcept;

}  // namespace uvms::drivers
