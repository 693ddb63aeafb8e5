#include "drivers/nav/navigation_sensor_health.hpp"

namespace uvms::drivers {
namespace {

// Health reasons are static strings (DeviceHealth::reason), in NavigationLink order.
struct LinkText {
  const char* name;
  const char* not_heard;
  const char* silent;
};
constexpr LinkText kLinkText[] = {
    {"ins", "no ins message yet", "no ins message within its timeout"},
    {"dvl", "no dvl message yet", "no dvl message within its timeout"},
    {"pressure", "no pressure message yet", "no pressure message within its timeout"},
    {"gps", "no gps message yet", "no gps message within its timeout"},
};
static_assert(sizeof(kLinkText) / sizeof(kLinkText[0]) == kNavigationLinkCount);

const LinkText& textOf(NavigationLink link) noexcept {
  return kLinkText[static_cast<int>(link)];
}

}  // namespace

const char* navigationLinkName(NavigationLink link) noexcept {
  return textOf(link).name;
}

std::array<bool, kNavigationLinkCount> fittedLinks(const NavSensorsConfig& sensors) noexcept {
  std::array<bool, kNavigationLinkCount> fitted{};
  fitted[static_cast<int>(NavigationLink::kIns)] =
      sensors.imu.has_value() || sensors.ahrs.has_value();
  fitted[static_cast<int>(NavigationLink::kDvl)] = sensors.dvl.has_value();
  fitted[static_cast<int>(NavigationLink::kPressure)] = sensors.depth.has_value();
  fitted[static_cast<int>(NavigationLink::kGps)] = sensors.gps.has_value();
  return fitted;
}

NavigationSensorHealth::NavigationSensorHealth(NavigationLink link, double timeout) noexcept
    : link_(link), timeout_(timeout) {}

void NavigationSensorHealth::begin() noexcept {
  health_ = {DeviceState::kStarting, -1.0, textOf(link_).not_heard};
}

void NavigationSensorHealth::heard(double now) noexcept {
  if (health_.state != DeviceState::kOffline) {
    health_.last_feedback = now;
  }
}

void NavigationSensorHealth::check(double now) noexcept {
  if (health_.state == DeviceState::kOffline || health_.last_feedback < 0.0) {
    return;
  }
  if (now - health_.last_feedback > timeout_) {
    health_.state = DeviceState::kFault;
    health_.reason = textOf(link_).silent;
  } else {
    health_.state = DeviceState::kOk;
    health_.reason = "ok";
  }
}

void NavigationSensorHealth::end() noexcept {
  health_.state = DeviceState::kOffline;
  health_.reason = "stopped";
}

}  // namespace uvms::drivers
