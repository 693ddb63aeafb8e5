#pragma once

// The vehicle's navigation device: the navigation filter
// (libuvms/navigation) over the navigation sensors (NavigationSensors: the
// vehicle's drivers or the simulator's sensor models), as the one
// NavigationDevice the control pipeline reads. Every update drains the
// sensors and runs one filter update per IMU sample, so the controller's pose
// is always the estimate.
//
// Health: starting until the filter is initialized, valid and every source
// the configuration requires has delivered an accepted sample (the depth must
// be known before the vehicle holds it); then ok while the estimate is valid
// and IMU samples keep arriving; fault otherwise, with the reason. A missing
// aiding source that does not invalidate the estimate (the DVL losing the
// bottom) is not a fault: it shows in the sample's missing_aiding and in the
// growing covariance. Which sensor is lost is the business of sensors():
// one NavigationSensorHealth per sensor the vehicle has (navigation.yaml's
// `sensors:` map), each ok while its sensor is heard within its timeout
// (navigation_sensor_health.hpp): the ins within device.imu_timeout, the dvl
// within filter.dvl.timeout, the pressure within filter.depth.timeout, the
// gps within filter.position.timeout.

#include <array>
#include <string>
#include <vector>

#include "drivers/interfaces/navigation_device.hpp"
#include "drivers/nav/navigation_sensor_health.hpp"
#include "drivers/nav/navigation_sensors.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/navigation/navigation_filter.hpp"

namespace uvms::drivers {

/// When the navigation device is ready and when it is in fault; the
/// `device:` map of apps/config/navigation.yaml.
struct FilteredNavigationConfig {
  /// Sources that must have delivered an accepted sample before the device
  /// is ok (indexed by navigation::Aiding).
  std::array<bool, navigation::kAidingCount> required{};
  /// [s] without an IMU sample before the device is in fault; also the ins
  /// link's timeout.
  double imu_timeout = 0.1;
  /// The sensors the vehicle has, whose links sensors() reports (indexed by
  /// NavigationLink; fittedLinks of the `sensors:` map for a navigation.yaml
  /// root). None by default.
  std::array<bool, kNavigationLinkCount> links{};

  /// Reads `{require: [attitude, depth, ...], imu_timeout: s}`; unknown
  /// sources and keys are ConfigErrors naming file, line and key.
  static FilteredNavigationConfig fromConfig(const ConfigNode& node);
};

/// NavigationDevice over a navigation filter and its sensors.
class FilteredNavigation final : public NavigationDevice {
 public:
  /// `sensors` must outlive the device.
  FilteredNavigation(NavigationSensors& sensors, const navigation::NavigationFilterConfig& filter,
                     const FilteredNavigationConfig& config);
  /// From a navigation.yaml root: its `filter` and `device` maps, and its
  /// `sensors` map for the links watched.
  FilteredNavigation(NavigationSensors& sensors, const ConfigNode& navigation);

  const char* name() const noexcept override { return "navigation"; }
  void start(double now) override;
  void update(double now) noexcept override;
  void stop() noexcept override;
  DeviceHealth health() const noexcept override { return health_; }

  const NavigationSample& sample() const noexcept override { return sample_; }
  /// The links of the configured sensors, in NavigationLink order: "ins",
  /// "dvl", "pressure", "gps" (those the vehicle has).
  [[nodiscard]] std::vector<const Device*> sensors() const override;
  /// The filter's latest output: covariance, status per source.
  const navigation::NavigationEstimate& estimate() const noexcept { return estimate_; }
  const navigation::NavigationCounters& counters() const noexcept { return filter_.counters(); }
  /// Samples the tick's queues could not hold, since construction.
  std::uint64_t droppedSamples() const noexcept {
    return imu_.dropped() + polled_.dropped() + aiding_.dropped();
  }

 private:
  void updateHealth(double now) noexcept;
  NavigationSensorHealth& linkOf(NavigationLink link) noexcept {
    return links_[static_cast<std::size_t>(link)];
  }

  NavigationSensors& sensors_;
  const FilteredNavigationConfig config_;
  navigation::NavigationFilter filter_;
  ImuQueue imu_;
  // The tick's aiding as polled, every sample heard (the filter's queue may
  // be full while the IMU is lost), then queued in aiding_, where aiding
  // waits for the next IMU sample.
  AidingQueue polled_;
  AidingQueue aiding_;
  navigation::NavigationEstimate estimate_;
  NavigationSample sample_;
  DeviceHealth health_;
  // Every link, driven whether fitted or not; sensors() lists the fitted.
  std::array<NavigationSensorHealth, kNavigationLinkCount> links_;
  double last_imu_ = -1.0;  // [s] host time of the last IMU sample's arrival
  bool ready_ = false;      // has been ok once
};

}  // namespace uvms::drivers
