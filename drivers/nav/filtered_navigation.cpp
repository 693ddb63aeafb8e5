#include "drivers/nav/filtered_navigation.hpp"

#include <cmath>

namespace uvms::drivers {
namespace {

constexpr int kPositionNorth = 0;
constexpr int kPositionEast = 1;
constexpr int kAttitudeDown = 8;  // dtheta about NED z: the heading error

// Health reasons are static strings (DeviceHealth::reason): one per source,
// in navigation::Aiding order, so that the pre-start gate names it.
constexpr const char* kRequiredSourceMissing[] = {
    "the required attitude source has delivered no accepted sample yet",
    "the required heading source has delivered no accepted sample yet",
    "the required dvl source has delivered no accepted sample yet",
    "the required depth source has delivered no accepted sample yet",
    "the required position source has delivered no accepted sample yet",
};
static_assert(sizeof(kRequiredSourceMissing) / sizeof(kRequiredSourceMissing[0]) ==
              navigation::kAidingCount);

// The sensor that sent an aiding sample: the INS's attitude and heading
// outputs are the ins's, every position fix the gps's.
NavigationLink senderOf(const navigation::AttitudeSample&) noexcept {
  return NavigationLink::kIns;
}
NavigationLink senderOf(const navigation::HeadingSample&) noexcept {
  return NavigationLink::kIns;
}
NavigationLink senderOf(const navigation::DvlSample&) noexcept {
  return NavigationLink::kDvl;
}
NavigationLink senderOf(const navigation::DepthSample&) noexcept {
  return NavigationLink::kPressure;
}
NavigationLink senderOf(const navigation::PositionFixSample&) noexcept {
  return NavigationLink::kGps;
}

// The `device` map, with the links of the sensors the `sensors` map configures.
FilteredNavigationConfig deviceConfig(const ConfigNode& navigation) {
  FilteredNavigationConfig config = FilteredNavigationConfig::fromConfig(navigation["device"]);
  config.links = fittedLinks(NavSensorsConfig::fromConfig(navigation["sensors"]));
  return config;
}

}  // namespace

FilteredNavigationConfig FilteredNavigationConfig::fromConfig(const ConfigNode& node) {
  node.expectOnly({"require", "imu_timeout"});
  FilteredNavigationConfig config;
  for (const ConfigNode& item : node["require"].elements()) {
    const auto name = item.as<std::string>();
    bool known = false;
    std::string list;
    for (int i = 0; i < navigation::kAidingCount; ++i) {
      const char* source = navigation::aidingName(static_cast<navigation::Aiding>(i));
      list += (list.empty() ? "" : ", ") + std::string(source);
      if (name == source) {
        config.required[static_cast<std::size_t>(i)] = true;
        known = true;
      }
    }
    if (!known) {
      item.fail("unknown aiding source '" + name + "' (sources: " + list + ")");
    }
  }
  config.imu_timeout = node.getInRange("imu_timeout", 1e-3, 10.0);
  return config;
}

FilteredNavigation::FilteredNavigation(NavigationSensors& sensors,
                                       const navigation::NavigationFilterConfig& filter,
                                       const FilteredNavigationConfig& config)
    : sensors_(sensors),
      config_(config),
      filter_(filter),
      // The link timeouts are the sources' own (navigation.yaml).
      links_{NavigationSensorHealth(NavigationLink::kIns, config.imu_timeout),
             NavigationSensorHealth(NavigationLink::kDvl, filter.dvl.timeout),
             NavigationSensorHealth(NavigationLink::kPressure, filter.depth.timeout),
             NavigationSensorHealth(NavigationLink::kGps, filter.position.timeout)} {}

FilteredNavigation::FilteredNavigation(NavigationSensors& sensors, const ConfigNode& navigation)
    : FilteredNavigation(sensors,
                         navigation::NavigationFilterConfig::fromConfig(navigation["filter"]),
                         deviceConfig(navigation)) {}

std::vector<const Device*> FilteredNavigation::sensors() const {
  std::vector<const Device*> out;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (config_.links[i]) {
      out.push_back(&links_[i]);
    }
  }
  return out;
}

void FilteredNavigation::start(double now) {
  sensors_.start(now);
  imu_.clear();
  polled_.clear();
  aiding_.clear();
  last_imu_ = now;  // the IMU timeout runs from the start
  ready_ = false;
  health_ = {DeviceState::kStarting, -1.0, "waiting for the navigation filter"};
  for (NavigationSensorHealth& link : links_) {
    link.begin();
  }
}

void FilteredNavigation::stop() noexcept {
  sensors_.stop();
  health_ = {DeviceState::kOffline, health_.last_feedback, "stopped"};
  for (NavigationSensorHealth& link : links_) {
    link.end();
  }
}

void FilteredNavigation::update(double now) noexcept {
  if (health_.state == DeviceState::kOffline) {
    return;
  }
  imu_.clear();
  polled_.clear();
  sensors_.poll(now, imu_, polled_);
  const std::size_t n = imu_.size();
  if (n > 0) {
    linkOf(NavigationLink::kIns).heard(now);
  }
  for (std::size_t i = 0; i < polled_.size(); ++i) {
    linkOf(std::visit([](const auto& s) noexcept { return senderOf(s); }, polled_[i])).heard(now);
    (void)aiding_.push(polled_[i]);  // a full queue counts the loss itself
  }
  for (NavigationSensorHealth& link : links_) {
    link.check(now);
  }
  for (std::size_t i = 0; i < n; ++i) {
    // The aiding goes with the newest IMU sample: its stamps are then at or
    // before the filter's newest tick, where the filter places them.
    const bool last = i + 1 == n;
    navigation::NavigationInput input;
    input.imu = imu_[i];
    input.aiding = last ? aiding_.data() : nullptr;
    input.aiding_count = last ? aiding_.size() : 0;
    filter_.update(input, estimate_);
  }
  if (n > 0) {
    // Aiding that arrived without an IMU sample waits for the next one.
    aiding_.clear();
    last_imu_ = now;
    const navigation::NavigationState& s = estimate_.state;
    sample_.stamp = estimate_.stamp;
    sample_.position = s.position;
    sample_.orientation = s.orientation;
    sample_.linear_velocity = estimate_.linear_velocity;
    sample_.angular_velocity = estimate_.angular_velocity;
    const auto& p = estimate_.covariance;
    sample_.position_stddev =
        std::sqrt(p(kPositionNorth, kPositionNorth) + p(kPositionEast, kPositionEast));
    sample_.heading_stddev = std::sqrt(p(kAttitudeDown, kAttitudeDown));
    sample_.missing_aiding = 0;
    for (int a = 0; a < navigation::kAidingCount; ++a) {
      if (estimate_.status.missing[static_cast<std::size_t>(a)]) {
        sample_.missing_aiding |= 1u << a;
      }
    }
  }
  updateHealth(now);
}

void FilteredNavigation::updateHealth(double now) noexcept {
  const navigation::NavigationStatus& status = estimate_.status;
  const char* problem = nullptr;
  if (now - last_imu_ > config_.imu_timeout) {
    problem = "no IMU sample within its timeout";
  } else if (!status.initialized) {
    problem = "the filter has no attitude yet";
  } else if (!status.valid) {
    problem =
        "the estimate is invalid (no attitude aiding, or the position uncertainty is "
        "beyond its limit)";
  }
  if (!ready_ && problem == nullptr) {
    for (int a = 0; a < navigation::kAidingCount; ++a) {
      if (config_.required[static_cast<std::size_t>(a)] &&
          !std::isfinite(status.last_accepted[static_cast<std::size_t>(a)])) {
        problem = kRequiredSourceMissing[a];
      }
    }
  }
  if (problem == nullptr) {
    ready_ = true;
    health_ = {DeviceState::kOk, sample_.stamp, "ok"};
    return;
  }
  health_.state = ready_ ? DeviceState::kFault : DeviceState::kStarting;
  health_.reason = problem;
}

}  // namespace uvms::drivers
