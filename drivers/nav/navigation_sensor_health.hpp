#pragma once

// The link health of one sensor behind the navigation: the INS, the DVL, the
// pressure sensor, the GPS. The navigation device's own health faults only
// when the IMU stops or the estimate turns invalid; a lost DVL shows there
// only as missing aiding and growing covariance. These name the lost sensor.
//
// A link is alive when the sensor is heard: any sample it delivered, usable
// by the filter or not. A DVL without bottom lock and a GPS receiver without
// a fix keep sending, so they are heard; whether their measurement is usable
// is the filter's business (missing aiding, the covariance). The timeout
// runs on the host time of each arrival, as the navigation's IMU timeout.
//
// FilteredNavigation owns one per sensor the vehicle has and drives it from
// its own start, update and stop (begin, heard, check, end). It is a Device
// only so that the mission can watch it beside the vehicle's other devices:
// its own start, update and stop do nothing.

#include <array>

#include "drivers/interfaces/device.hpp"
#include "drivers/nav/nav_sensor_config.hpp"

namespace uvms::drivers {

/// The sensors behind the navigation, named as the fault matrix and the
/// mission log name them.
enum class NavigationLink : int { kIns = 0, kDvl, kPressure, kGps, kCount };
inline constexpr int kNavigationLinkCount = static_cast<int>(NavigationLink::kCount);

/// "ins", "dvl", "pressure", "gps".
[[nodiscard]] const char* navigationLinkName(NavigationLink link) noexcept;

/// Which links a vehicle with the sensors `sensors` (navigation.yaml's
/// `sensors:` map) has, indexed by NavigationLink: the ins with an `imu` or
/// an `ahrs` (the INS's two outputs), the dvl with a `dvl`, the pressure
/// with a `depth`, the gps with a `gps`.
[[nodiscard]] std::array<bool, kNavigationLinkCount> fittedLinks(
    const NavSensorsConfig& sensors) noexcept;

/// One navigation sensor's link as a Device: starting until first heard, ok
/// while heard within its timeout, fault once silent for longer, offline
/// when not started or stopped.
class NavigationSensorHealth final : public Device {
 public:
  /// `timeout` [s] of host time without a message before the link is in fault.
  NavigationSensorHealth(NavigationLink link, double timeout) noexcept;

  const char* name() const noexcept override { return navigationLinkName(link_); }
  /// No-ops: FilteredNavigation drives the link (begin, heard, check, end).
  void start(double) override {}
  void update(double) noexcept override {}
  void stop() noexcept override {}
  DeviceHealth health() const noexcept override { return health_; }

  /// Starts watching the link: starting until the sensor is heard.
  void begin() noexcept;
  /// A message of the sensor arrived at host time `now` [s].
  void heard(double now) noexcept;
  /// Updates the health at host time `now` [s]: ok while the last message
  /// is at most the timeout old, fault after. Does nothing unless begun.
  void check(double now) noexcept;
  /// Stops watching: offline.
  void end() noexcept;

  [[nodiscard]] NavigationLink link() const noexcept { return link_; }
  /// [s]
  [[nodiscard]] double timeout() const noexcept { return timeout_; }

 private:
  NavigationLink link_;
  double timeout_;
  DeviceHealth health_;
};

}  // namespace uvms::drivers
